// texel/scene/scene_passes.hpp — the parts of renderScene besides the shaded objects,
// each a pass of its own: the skybox behind everything, the geometric silhouette edges
// over an object, and the particle systems (blended, drawn last).
#pragma once

#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/scene_uniforms.hpp"

namespace texel {

// Draws the environment as seen from the camera (rotation only) at the far plane, with
// depth test GL_LEQUAL and no depth write: call it after clearing, before the objects.
void drawSkybox(Context& ctx, Framebuffer& fb, const EnvironmentMap& env, const mat4& view,
                const mat4& projection);

// Draws the edges shared by a front-facing and a back-facing triangle of the object as it
// is drawn with `u` (its wave and morph applied), as lines of edges.width pixels.
void drawEdgeLines(Context& ctx, Framebuffer& fb, const SceneObject& object, const shaders::SceneUniforms& u);

// Draws the emitter's particles alive at time t as point sprites.
void drawParticles(Context& ctx, Framebuffer& fb, const ParticleEmitter& emitter, float t, const mat4& view,
                   const mat4& projection);

}  // namespace texel
