#pragma once
#include "model/Spheres.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Spheres as exact imposters (vtkOpenGLSphereMapper: one point per sphere,
// the sphere ray-cast in the fragment shader), or as tessellated meshes
// where imposters cannot serve: textures, and front sides that are not
// filled (outlines, points, culled).
ShapeDrawing sphereDrawing(const model::SphereSet& spheres);

// Rings and segments of the tessellated spheres.
constexpr int kSphereRings = 16;
constexpr int kSphereSegments = 32;

}  // namespace vtk
}  // namespace rglvtk
