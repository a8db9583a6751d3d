#pragma once
#include "model/Quality.h"
#include "model/Spheres.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Spheres as exact imposters (vtkOpenGLSphereMapper: one point per sphere,
// the sphere ray-cast in the fragment shader), or as tessellated meshes
// where imposters cannot serve: textures, and front sides that are not
// filled (outlines, points, culled).
// quality.spheres = Mesh draws every sphere as a mesh: the model's
// (SphereSet::drawn(), context.sphereSegments segments).
ShapeDrawing sphereDrawing(const model::SphereSet& spheres, const model::Quality& quality,
                           const model::DrawContext& context);

}  // namespace vtk
}  // namespace rglvtk
