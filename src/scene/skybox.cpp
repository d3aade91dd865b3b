// The skybox pass (scene/scene_passes.hpp): the environment drawn behind everything as the
// camera sees it. One triangle covers the window (clip-space (-1,-1), (3,-1), (-1,3)) at
// the far plane (z = w, window depth = the far depth range); each vertex carries the
// eye-space point of the far plane it projects to, p = inverse(projection) * (x, y, 1, 1),
// and the fragment looks the environment up along normalize(p): the view ray through the
// pixel. The lookup is environmentGrad's (shading/environment_map.hpp): world space
// (eyeToWorld = the inverse of the view's rotation, so the camera's position does not
// matter) for cube and lat-long maps, eye space for a sphere map, as GL_SPHERE_MAP is.
// Depth test GL_LEQUAL against the cleared depth, no depth write: the objects drawn after
// it cover it.
#include <array>

#include "texel/error.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/environment_map.hpp"

namespace texel {

namespace {

struct SkyboxShader {
  struct Uniforms {
    mat4 inverseProjection{1};
    mat3 eyeToWorld{1};
    const EnvironmentMap* environment = nullptr;
  };
  struct Varyings {
    vec3 farPoint;  // eye space
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    static constexpr std::array<vec2, 3> corners = {vec2(-1, -1), vec2(3, -1), vec2(-1, 3)};
    const vec2 c = corners[in.vertexID % 3];
    gl.position = vec4(c, 1.0f, 1.0f);  // z = w: on the far plane
    const vec4 p = u.inverseProjection * vec4(c, 1.0f, 1.0f);
    return {vec3(p) / p.w};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 c = environment(*u.environment, u.eyeToWorld, f, [](const Varyings& v) { return normalize(v.farPoint); });
    return vec4(vec3(c), 1.0f);
  }
};

}  // namespace

void drawSkybox(Context& ctx, Framebuffer& fb, const EnvironmentMap& env, const mat4& view, const mat4& projection) {
  if (env.kind == EnvironmentKind::None) return;
  SkyboxShader::Uniforms u;
  u.inverseProjection = glm::inverse(projection);
  u.eyeToWorld = glm::transpose(mat3(view));  // the view's rotation is orthonormal
  u.environment = &env;
  DrawState st;
  st.depth = {true, DepthFunc::LEqual, false};
  VertexArray va;  // the corners come from gl_VertexID
  draw<SkyboxShader>(ctx, fb, st, va, u, DrawCall::arrays(0, 3));
}

}  // namespace texel
