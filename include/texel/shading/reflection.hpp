// texel/shading/reflection.hpp — the scene shaders of environment mapping (ShaderKind
// Reflect, Refract, Fresnel), after the slides' "Reflection Map Vertex/Fragment Shader"
// and their "reflection map or refraction map (for example: to simulate water)":
//
//   ReflectSurface   R = reflect(I, N) = I - 2 dot(N, I) N in eye space, I = the unit
//                    vector from the eye to the surface, brought to world space with
//                    SceneUniforms::eyeToWorld for the lookup; the colour is
//                    mix(lit surface, environment(R), material.reflectivity) — 1 is a
//                    pure mirror, 0 the Phong-lit surface (its texture or base colour).
//   RefractSurface   T = refract(I, N, eta) with eta = 1 / material.ior (air into the
//                    surface: water 1.33, glass 1.5), Snell's law n1 sin(theta1) =
//                    n2 sin(theta2); the colour is environment(T) * material.refractionTint.
//                    One interface only, as the slides' shader: the ray is not traced
//                    out of the back of the object. Where refract() returns 0 (total
//                    internal reflection: only when eta > 1, i.e. ior < 1) it is the
//                    reflection.
//   FresnelSurface   mix(refracted, reflected, F) with Schlick's approximation
//                    F = F0 + (1 - F0) (1 - cos theta)^5, F0 = ((ior - 1) / (ior + 1))^2,
//                    cos theta = dot(-I, N); F = 1 under total internal reflection.
//
// Notes:
// - The slides' vertex shader writes R = reflect(-eyePos.xyz, N), which reflects the
//   vector from the surface TO the eye and so points into the surface; GLSL's reflect
//   expects the incident vector, eye to surface, as here.
// - R is computed per fragment from the interpolated eye position and normal (the slides
//   interpolate R from the vertices; per fragment is the same on flat faces up to the
//   normalisation, and better on curved ones), and on all four lanes of the quad so that
//   the lookup's LOD comes from its screen-space derivatives.
// - The normal faces the viewer (two-sided, gl_FrontFacing), so the inside of an open
//   mesh reflects too.
// - Without an environment (SceneUniforms::environment null: the scene has none) the
//   three shaders draw the material as PhongLit does, so a scene without an environment
//   still shows its objects.
// - The vertex stage is surfaceVertex(): waves and morphs apply.
#pragma once

#include <cmath>

#include "texel/shading/environment_map.hpp"
#include "texel/shading/lit.hpp"

namespace texel::shaders {

// Schlick's Fresnel reflectance for an interface of index of refraction ior (from air),
// at cos theta = cosTheta (the angle between the view ray and the normal).
inline float fresnelF0(float ior) {
  const float r = (ior - 1.0f) / (ior + 1.0f);
  return r * r;
}
inline float schlickFresnel(float cosTheta, float ior) {
  const float f0 = fresnelF0(ior);
  const float c = 1.0f - std::clamp(cosTheta, 0.0f, 1.0f);
  return f0 + (1.0f - f0) * c * c * c * c * c;
}

// The shared part: varyings, the vertex stage, the view ray and the facing normal.
struct EnvironmentSurface {
  using Uniforms = SceneUniforms;
  using Varyings = SurfaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return surfaceVaryings(u, in, gl); }
  // I: unit, eye to surface (the eye is at the origin of eye space).
  static vec3 incident(const Varyings& v) {
    const float len = length(v.eyePos);
    return len > 0.0f ? v.eyePos / len : vec3(0, 0, -1);
  }
  static vec3 reflected(const Varyings& v, bool frontFacing) {
    return reflect(incident(v), faceForward(v.normal, frontFacing));
  }
  // refract(I, N, 1/ior), or the reflection where it is 0 (total internal reflection).
  static vec3 refracted(const Varyings& v, bool frontFacing, float ior) {
    const vec3 I = incident(v), N = faceForward(v.normal, frontFacing);
    const vec3 T = refract(I, N, 1.0f / ior);
    return dot(T, T) > 0.0f ? T : reflect(I, N);
  }
  // The material lit as PhongLit lights it.
  static vec4 lit(const Uniforms& u, const Fragment<Varyings>& f) {
    const Varyings& v = f.in();
    const vec3 N = faceForward(v.normal, f.frontFacing);
    return shadeSurface(u, f, &Varyings::uv, illuminate(u, *u.material, v.eyePos, N, normalize(-v.eyePos)));
  }
};

struct ReflectSurface : EnvironmentSurface {
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 surface = lit(u, f);
    if (!u.environment) return surface;
    const bool ff = f.frontFacing;
    const vec4 env = environment(*u.environment, u.eyeToWorld, f, [ff](const Varyings& v) { return reflected(v, ff); });
    return vec4(mix(vec3(surface), vec3(env), u.material->reflectivity), surface.a);
  }
};

struct RefractSurface : EnvironmentSurface {
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    if (!u.environment) return lit(u, f);
    const bool ff = f.frontFacing;
    const float ior = u.material->ior;
    const vec4 env =
        environment(*u.environment, u.eyeToWorld, f, [ff, ior](const Varyings& v) { return refracted(v, ff, ior); });
    return vec4(vec3(env) * u.material->refractionTint, u.material->baseColor.a);
  }
};

struct FresnelSurface : EnvironmentSurface {
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    if (!u.environment) return lit(u, f);
    const bool ff = f.frontFacing;
    const float ior = u.material->ior;
    const Varyings& v = f.in();
    const vec3 I = incident(v), N = faceForward(v.normal, ff);
    const vec3 T = refract(I, N, 1.0f / ior);
    const float F = dot(T, T) == 0.0f ? 1.0f : schlickFresnel(dot(-I, N), ior);
    const vec3 reflectedColor =
        vec3(environment(*u.environment, u.eyeToWorld, f, [ff](const Varyings& w) { return reflected(w, ff); }));
    const vec3 refractedColor =
        vec3(environment(*u.environment, u.eyeToWorld, f, [ff, ior](const Varyings& w) { return refracted(w, ff, ior); })) *
        u.material->refractionTint;
    return vec4(mix(refractedColor, reflectedColor, F), u.material->baseColor.a);
  }
};

}  // namespace texel::shaders
