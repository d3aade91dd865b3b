#include "texel/scene/model.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <system_error>
#include <thread>

#include "texel/error.hpp"
#include "texel/geometry/gltf.hpp"
#include "texel/geometry/obj_reader.hpp"
#include "texel/geometry/obj_text.hpp"
#include "texel/image/io.hpp"

namespace texel {

const Texture2D* Model::textureFor(int material) const {
  if (material >= 0 && size_t(material) < materialTextures.size() && materialTextures[size_t(material)])
    return materialTextures[size_t(material)].get();
  return texture.get();
}

std::shared_ptr<const Texture2D> Model::withMipmaps(const std::shared_ptr<const Texture2D>& t) const {
  if (!t || t->levelCount() > 1) return t;
  for (const auto& [texture, withChain] : builtMipmaps)
    if (texture == t) return withChain;
  auto copy = std::make_shared<Texture2D>(*t);
  copy->generateMipmaps();
  return copy;
}

void Model::ensureMipmaps() {
  std::map<const Texture2D*, std::shared_ptr<const Texture2D>> done;  // shared textures once
  auto withMips = [&](std::shared_ptr<const Texture2D>& t) {
    if (!t) return;
    auto it = done.find(t.get());
    if (it == done.end()) it = done.emplace(t.get(), withMipmaps(t)).first;
    t = it->second;
  };
  withMips(texture);
  for (auto& t : materialTextures) withMips(t);
  builtMipmaps.clear();
}

namespace {

std::shared_ptr<const Texture2D> textureFrom(const Image& image, const std::string& name, ImageOrigin origin) {
  if (image.type() != ComponentType::UInt8) throw Error(name + ": only 8-bit images can be base-colour textures");
  return std::make_shared<const Texture2D>(image, origin);
}

std::shared_ptr<const Texture2D> loadTexture(const std::string& path, ImageOrigin origin = ImageOrigin::BottomLeft) {
  return textureFrom(loadImage(path), path, origin);
}

// The first lines of a file, up to `bytes` of it; none when it cannot be read.
std::string fileStart(const std::string& path, size_t bytes) {
  std::string text(bytes, '\0');
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  const size_t got = file ? std::fread(text.data(), 1, bytes, file.get()) : 0;
  text.resize(got < bytes ? got : text.find_last_of('\n', got - 1) + 1);  // a line cut short: left out
  return text;
}

using TextureKey = std::pair<std::string, int>;  // a file and the ImageOrigin its rows are read in

// Texture files loaded on a worker thread while the caller goes on (loadModel: the OBJ's
// geometry parses meanwhile), and their mip chains when asked for. take() hands over each
// texture as loadTexture would have given it there and then, its exception included; a chain
// that could not be built is left for ensureMipmaps to build (and say what is wrong). The
// destructor waits for the worker.
class TextureLoads {
 public:
  TextureLoads() = default;
  TextureLoads(const TextureLoads&) = delete;
  TextureLoads& operator=(const TextureLoads&) = delete;
  ~TextureLoads() { join(); }

  // Starts on the base-colour textures of `materials` (once only).
  void start(const std::vector<Material>& materials, bool mipmaps) {
    for (const Material& m : materials) {
      const TextureKey key(m.baseColorTexture.path, int(m.imageOrigin));
      if (!key.first.empty() && std::none_of(loads_.begin(), loads_.end(), [&](const Load& l) { return l.key == key; }))
        loads_.push_back({key, nullptr, nullptr, nullptr});
    }
    if (loads_.empty()) return;
    try {
      worker_ = std::thread([this, mipmaps] {
        for (Load& l : loads_) {  // only this thread touches loads_ until join()
          try {
            l.texture = loadTexture(l.key.first, ImageOrigin(l.key.second));
          } catch (...) {
            l.error = std::current_exception();
            continue;
          }
          if (!mipmaps) continue;
          try {
            auto withChain = std::make_shared<Texture2D>(*l.texture);
            withChain->generateMipmaps();
            l.withChain = std::move(withChain);
          } catch (const std::exception&) {  // left to ensureMipmaps
          }
        }
      });
    } catch (const std::system_error&) {
      loads_.clear();  // no thread to be had: take() loads each one itself
    }
  }

  // The texture of `key`: the worker's (or what its load threw), else loaded now; `withChain`:
  // the worker's mip chain of it, if any.
  std::shared_ptr<const Texture2D> take(const TextureKey& key, std::shared_ptr<const Texture2D>& withChain) {
    join();
    for (Load& l : loads_)
      if (l.key == key) {
        if (l.error) std::rethrow_exception(l.error);
        withChain = l.withChain;
        return l.texture;
      }
    return loadTexture(key.first, ImageOrigin(key.second));
  }

 private:
  void join() {
    if (worker_.joinable()) worker_.join();
  }

  struct Load {
    TextureKey key;
    std::shared_ptr<const Texture2D> texture, withChain;
    std::exception_ptr error;
  };
  std::vector<Load> loads_;
  std::thread worker_;
};

}  // namespace

Model loadModel(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  Model model;
  TextureLoads early;
  if (ext == ".obj") {  // loadObj, the textures of the .mtl files named on top loading meanwhile
    early.start(wavefront::leadingObjMaterials(fileStart(path, size_t(64) << 10), path),
                usesMipmaps(model.sampler.minFilter));
    const std::string text = wavefront::readWholeFile(path, "OBJ");
    model.mesh = wavefront::parseObj(text, path, wavefront::objChunkCount(text.size()));
  } else if (ext == ".gltf" || ext == ".glb") {
    model.mesh = loadGltf(path);
  } else {
    throw Error(path + ": unsupported model format '" + ext + "' (supported: .obj, .gltf, .glb)");
  }
  std::map<TextureKey, std::shared_ptr<const Texture2D>> loaded;  // each file once
  std::map<const Image*, std::shared_ptr<const Texture2D>> embedded;
  for (const Material& m : model.mesh.materials) {
    std::shared_ptr<const Texture2D> tex;
    const MaterialTexture& t = m.baseColorTexture;
    if (!t.path.empty()) {
      const auto key = std::make_pair(t.path, int(m.imageOrigin));
      auto it = loaded.find(key);
      if (it == loaded.end()) {
        std::shared_ptr<const Texture2D> withChain;
        it = loaded.emplace(key, early.take(key, withChain)).first;
        if (withChain) model.builtMipmaps.emplace_back(it->second, std::move(withChain));
      }
      tex = it->second;
    } else if (t.image) {
      auto it = embedded.find(t.image.get());
      if (it == embedded.end())
        it = embedded.emplace(t.image.get(), textureFrom(*t.image, path + " (embedded image)", m.imageOrigin)).first;
      tex = it->second;
    }
    model.materialTextures.push_back(tex);
    model.materialSamplers.push_back(t.sampler);
  }
  return model;
}

void overrideTexture(Model& model, const std::string& path) {
  // Rows as the model's texture coordinates expect them (OBJ: bottom-left origin; glTF: top-left).
  const ImageOrigin origin = model.mesh.materials.empty() ? ImageOrigin::BottomLeft : model.mesh.materials[0].imageOrigin;
  model.texture = loadTexture(path, origin);
  for (auto& t : model.materialTextures) t = model.texture;
  model.builtMipmaps.clear();  // of the textures replaced
}

}  // namespace texel
