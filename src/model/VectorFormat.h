#pragma once

namespace rglvtk {
namespace model {

// Vector graphics formats of rgl.postscript(). A plain value here, not in
// vtk/, so that its name table (model/Names.h) needs no VTK.
enum class VectorFormat { Ps, Eps, Pdf, Tex, Svg };

}  // namespace model
}  // namespace rglvtk
