// texel/geometry/obj_text.hpp — loadObj (geometry/obj.hpp) in its stages, for callers that
// hold the file's text already: loadModel starts the textures of the .mtl files named at the
// top of the file while the geometry parses, the tests read a text serially and in chunks.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "texel/geometry/mesh.hpp"

namespace texel::wavefront {

// The mesh of an OBJ file whose content is `text`; `path` names it in the messages, and the
// mtllib files are relative to its folder. `chunks` == 1 reads the statements in order on
// this thread (the reference); n > 1 cuts the text at line boundaries into n pieces read on n
// threads and merged: the same mesh, warnings and errors (what goes wrong in any piece is
// read again in order, so that the message names the first bad line). loadObj is
// readWholeFile, then this with objChunkCount(text.size()).
Mesh parseObj(std::string_view text, const std::string& path, size_t chunks, std::string* warnings = nullptr);

// parseObj's chunked reader on its own (chunks > 1): the mesh, or nullopt when something in
// the text is wrong (parseObj then reads it in order, for the message).
std::optional<Mesh> parseObjInChunks(std::string_view text, const std::string& path, size_t chunks,
                                     std::string* warnings = nullptr);

// How many pieces loadObj reads a text of `bytes` in: 1 below 256 KiB (a thread costs more
// than it saves), else one per hardware thread (2 when unknown, at most 8), each at least
// 128 KiB.
size_t objChunkCount(size_t bytes);

// The materials of the .mtl files that the mtllib statements before the first v, vt, vn or f
// name, read as loadObj reads them: what loadModel can start on before the geometry is
// parsed. `text` may be the file's first lines only. Problems are left to loadObj to report:
// a library that cannot be read is skipped.
std::vector<Material> leadingObjMaterials(std::string_view text, const std::string& path);

}  // namespace texel::wavefront
