#pragma once
#include <vector>

#include "model/Color.h"
#include "model/Material.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// RGL's lighting model (SPEC 5): OpenGL's fixed-function lighting with
// directional and point lights (no attenuation), two-sided. This is the one
// definition; the GPU runs it per vertex with a local viewer (towardsViewer
// the unit vector from the vertex to the eye, vtk/ShadingCode.h's
// vertexLightingCode()), or per pixel with towardsViewer (0, 0, 1) under
// rgl.quality(lighting = "pixel") (specularCode()); tests compare its pixels
// with this and with rgl 1.0.1's (test-lighting.R).

// A light in eye coordinates: directional (`towards`) or, when
// `positional`, a point light at `position`.
struct EyeLight {
  Vec3 towards{0, 0, 1};  // unit direction towards a directional light
  Color diffuse{1, 1, 1, 1};
  Color specular{1, 1, 1, 1};
  bool positional = false;
  Vec3 position{0, 0, 0};
};

// The light-independent part of a material.
struct LitMaterial {
  // The material's ambient colour times the sum of the lights' ambient
  // colours, plus its emission, each channel at most 1.
  Color ambient{0, 0, 0, 1};
  Color specular{1, 1, 1, 1};
  double shininess = 50.0;
};

LitMaterial litMaterial(const Material& material, const Color& lightAmbientSum);

// The colour of a vertex of colour `base` (the diffuse colour, with its
// alpha) whose unit normal is `normal`, seen from the unit direction
// `towardsViewer` (eye coordinates: (0, 0, 1)): the ambient term, plus per
// light max(0, n.l) times the light's diffuse colour times base, plus where
// n.l > 0 the Blinn term (n.h)^shininess (0^0 = 1) times the light's and the
// material's specular colours, h the unit half vector of l and the view
// direction; each channel at most 1. Two-sided lighting lights a back face
// with its normal reversed: pass the normal of the side that is seen.
// A point light's direction is the unit vector from the lit point `at`
// (eye coordinates) to it; lightVertex() lights the eye's origin, for
// directional lights alone.
Color lightPoint(const Vec3& at, const Vec3& normal, const Vec3& towardsViewer, const Color& base,
                 const LitMaterial& material, const std::vector<EyeLight>& lights);
Color lightVertex(const Vec3& normal, const Vec3& towardsViewer, const Color& base,
                  const LitMaterial& material, const std::vector<EyeLight>& lights);

}  // namespace model
}  // namespace rglvtk
