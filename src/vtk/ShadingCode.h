#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "model/Background.h"

namespace rglvtk {
namespace vtk {

// The GPU's implementation of the model's shading: fragment-shader code
// that ShapeActors appends to VTK's lighting code (//VTK::Light::Impl),
// where gl_FragData[0] holds the lit colour. The formulas are those of
// model/Lighting.h and model::fogFactor(); tests render them and compare
// the pixels with the C++ values (test-lighting.R, test-environment.R).

// rgl.quality(lighting = "pixel"): the infinite-viewer Blinn specular term
// of model::lightPoint() for one
// light per entry of `positional`, replacing VTK's (which reflects towards
// the eye point and so draws a radial hot spot): a flat face has one colour
// under a directional light. Reads VTK's `diffuse` (already times the
// material colour), ambientColor, normalVCVSOutput, specularPower and
// specularColor, and our uniforms rglLightSpecular<i>, each light's specular
// colour; a directional light's lightDirectionVC<i>, a point light's
// (`positional[i]`) lightPositionVC<i> and the fragment's vertexVC, which
// VTK declares when any light of the renderer is positional (its "light
// complexity" 3, where lightDirectionVC<i> stays what it was).
// With `separate` (textured shapes) the highlight is left in
// rglSeparateSpecular, added after the texture has modulated the colour, as
// RGL did (GL_SEPARATE_SPECULAR_COLOR): a white highlight stays white.
std::string specularCode(const std::vector<bool>& positional, bool separate);

// RGL's lighting per vertex (SPEC 5, model::lightPoint() with the viewer at
// the eye: GL_LIGHT_MODEL_LOCAL_VIEWER), for the vertex shader. Both sides
// are lit, the back with the normal reversed (two-sided lighting), each
// colour clamped to 1 at the vertex as OpenGL clamps it, and handed to the
// fragment shader in rglFront/rglBack (with `separate`, textured shapes,
// the highlight apart in rglFrontSpecular/rglBackSpecular), `flat` (one
// colour per triangle, from its last vertex, OpenGL's provoking vertex) for
// flat shading. Reads VTK's normalVCVSOutput and vertexVCVSOutput, its
// light uniforms lightColor<i> (the diffuse colour), lightDirectionVC<i>
// and for point lights (`positional[i]`) lightPositionVC<i>, the vertex
// colour scalarColor (`scalars`) or our rglBaseColor, and our rglAmbient
// (model::litMaterial()'s ambient term), rglMaterialSpecular, rglShininess
// and rglLightSpecular<i>.
struct VertexLightingCode {
  std::string vertexDeclarations;
  std::string vertexImpl;
  std::string fragmentDeclarations;
  // Replaces VTK's own lighting (//VTK::Light::Impl) in the fragment shader.
  std::string fragmentImpl;
};
VertexLightingCode vertexLightingCode(const std::vector<bool>& positional, bool scalars,
                                      bool flat, bool separate);

// model::fogFactor() of the fragment's eye distance, from 1 / gl_FragCoord.w
// (perspective) or from its depth between rglFogNear and rglFogFar
// (orthographic, rglFogOrtho = 1), mixed with rglFogColor. Empty for NoFog.
std::string fogCode(model::FogType type);

}  // namespace vtk
}  // namespace rglvtk
