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

// The infinite-viewer Blinn specular term of model::lightPoint() for one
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

// model::fogFactor() of the fragment's eye distance, from 1 / gl_FragCoord.w
// (perspective) or from its depth between rglFogNear and rglFogFar
// (orthographic, rglFogOrtho = 1), mixed with rglFogColor. Empty for NoFog.
std::string fogCode(model::FogType type);

}  // namespace vtk
}  // namespace rglvtk
