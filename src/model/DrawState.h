#pragma once

namespace rglvtk {
namespace model {

// OpenGL's depth comparisons, rgl's depth_test values in rgl's order
// ("never" and "always" spelled so that X11's macro Always does not hit).
enum class DepthTest { NeverPass, Less, Equal, LEqual, Greater, NotEqual, GEqual, AlwaysPass };

// OpenGL's blend factors, rgl's blend values in rgl's order.
enum class BlendFactor {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate
};

// How a shape meets the depth and colour buffers already drawn: rgl's
// material properties depth_test, depth_mask, blend and polygon_offset
// (drawn by vtk/DrawStateActor.h). The defaults are OpenGL's usual drawing,
// which every shape had before these existed.
struct DrawState {
  DepthTest depthTest = DepthTest::Less;
  bool depthMask = true;
  // The factors of the shape's colour (source) and of the colour behind it
  // (destination) where it is translucent.
  BlendFactor blendSource = BlendFactor::SrcAlpha;
  BlendFactor blendDestination = BlendFactor::OneMinusSrcAlpha;
  // glPolygonOffset(factor, units) for filled faces.
  double offsetFactor = 0;
  double offsetUnits = 0;

  bool defaultBlend() const {
    return blendSource == BlendFactor::SrcAlpha && blendDestination == BlendFactor::OneMinusSrcAlpha;
  }
  bool isDefault() const {
    return depthTest == DepthTest::Less && depthMask && defaultBlend() && offsetFactor == 0 &&
           offsetUnits == 0;
  }
};

}  // namespace model
}  // namespace rglvtk
