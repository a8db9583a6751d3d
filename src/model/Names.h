#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "model/Background.h"
#include "model/Material.h"
#include "model/Quality.h"
#include "model/Scene.h"
#include "model/Shape.h"
#include "model/VectorFormat.h"

namespace rglvtk {
namespace model {

// One table of {value, name} per enum that R names, read in both directions
// (parse() from R, name() back to R), so the two can never disagree. The
// names are R's; the order is the one error messages list them in.
template <typename E>
struct NameTable;  // specialised below: `static constexpr std::array<std::pair<E, const char*>, N> entries`

template <>
struct NameTable<FaceStyle> {
  static constexpr std::array<std::pair<FaceStyle, const char*>, 4> entries{{
      {FaceStyle::Fill, "fill"},
      {FaceStyle::Line, "line"},
      {FaceStyle::Point, "point"},
      {FaceStyle::Cull, "cull"},
  }};
};

template <>
struct NameTable<TexType> {
  static constexpr std::array<std::pair<TexType, const char*>, 5> entries{{
      {TexType::Rgb, "rgb"},
      {TexType::Rgba, "rgba"},
      {TexType::Alpha, "alpha"},
      {TexType::Luminance, "luminance"},
      {TexType::LuminanceAlpha, "luminance.alpha"},
  }};
};

template <>
struct NameTable<TexFilter> {
  static constexpr std::array<std::pair<TexFilter, const char*>, 6> entries{{
      {TexFilter::Nearest, "nearest"},
      {TexFilter::Linear, "linear"},
      {TexFilter::NearestMipmapNearest, "nearest.mipmap.nearest"},
      {TexFilter::NearestMipmapLinear, "nearest.mipmap.linear"},
      {TexFilter::LinearMipmapNearest, "linear.mipmap.nearest"},
      {TexFilter::LinearMipmapLinear, "linear.mipmap.linear"},
  }};
};

// rgl's depth_test and blend values (model/DrawState.h).
template <>
struct NameTable<DepthTest> {
  static constexpr std::array<std::pair<DepthTest, const char*>, 8> entries{{
      {DepthTest::NeverPass, "never"},
      {DepthTest::Less, "less"},
      {DepthTest::Equal, "equal"},
      {DepthTest::LEqual, "lequal"},
      {DepthTest::Greater, "greater"},
      {DepthTest::NotEqual, "notequal"},
      {DepthTest::GEqual, "gequal"},
      {DepthTest::AlwaysPass, "always"},
  }};
};

template <>
struct NameTable<BlendFactor> {
  static constexpr std::array<std::pair<BlendFactor, const char*>, 15> entries{{
      {BlendFactor::Zero, "zero"},
      {BlendFactor::One, "one"},
      {BlendFactor::SrcColor, "src_color"},
      {BlendFactor::OneMinusSrcColor, "one_minus_src_color"},
      {BlendFactor::DstColor, "dst_color"},
      {BlendFactor::OneMinusDstColor, "one_minus_dst_color"},
      {BlendFactor::SrcAlpha, "src_alpha"},
      {BlendFactor::OneMinusSrcAlpha, "one_minus_src_alpha"},
      {BlendFactor::DstAlpha, "dst_alpha"},
      {BlendFactor::OneMinusDstAlpha, "one_minus_dst_alpha"},
      {BlendFactor::ConstantColor, "constant_color"},
      {BlendFactor::OneMinusConstantColor, "one_minus_constant_color"},
      {BlendFactor::ConstantAlpha, "constant_alpha"},
      {BlendFactor::OneMinusConstantAlpha, "one_minus_constant_alpha"},
      {BlendFactor::SrcAlphaSaturate, "src_alpha_saturate"},
  }};
};

// Only the stacks themselves: classic RGL's "bboxdeco" (the bbox) and "all"
// (every stack, and the viewpoint for rgl.clear) are spellings of R's API,
// which R/scene.R maps onto these before any call reaches C++.
template <>
struct NameTable<StackType> {
  static constexpr std::array<std::pair<StackType, const char*>, 3> entries{{
      {StackType::Shapes, "shapes"},
      {StackType::Lights, "lights"},
      {StackType::BBox, "bbox"},
  }};
};

template <>
struct NameTable<ShapeKind> {
  static constexpr std::array<std::pair<ShapeKind, const char*>, 11> entries{{
      {ShapeKind::Points, "points"},
      {ShapeKind::Lines, "lines"},
      {ShapeKind::Triangles, "triangles"},
      {ShapeKind::Quads, "quads"},
      {ShapeKind::Spheres, "spheres"},
      {ShapeKind::Surface, "surface"},
      {ShapeKind::Texts, "texts"},
      {ShapeKind::Sprites, "sprites"},
      {ShapeKind::AbcLines, "abclines"},
      {ShapeKind::Planes, "planes"},
      {ShapeKind::ClipPlanes, "clipplanes"},
  }};
};

template <>
struct NameTable<FogType> {
  static constexpr std::array<std::pair<FogType, const char*>, 4> entries{{
      {FogType::NoFog, "none"},
      {FogType::Linear, "linear"},
      {FogType::Exp, "exp"},
      {FogType::Exp2, "exp2"},
  }};
};

template <>
struct NameTable<Quality::Transparency> {
  static constexpr std::array<std::pair<Quality::Transparency, const char*>, 2> entries{{
      {Quality::Transparency::Peel, "peel"},
      {Quality::Transparency::Fifo, "fifo"},
  }};
};

template <>
struct NameTable<Quality::AntiAlias> {
  static constexpr std::array<std::pair<Quality::AntiAlias, const char*>, 3> entries{{
      {Quality::AntiAlias::Off, "none"},
      {Quality::AntiAlias::Fxaa, "fxaa"},
      {Quality::AntiAlias::Ssaa, "ssaa"},
  }};
};

template <>
struct NameTable<Quality::Spheres> {
  static constexpr std::array<std::pair<Quality::Spheres, const char*>, 2> entries{{
      {Quality::Spheres::Imposter, "imposter"},
      {Quality::Spheres::Mesh, "mesh"},
  }};
};

template <>
struct NameTable<Quality::Lighting> {
  static constexpr std::array<std::pair<Quality::Lighting, const char*>, 2> entries{{
      {Quality::Lighting::Vertex, "vertex"},
      {Quality::Lighting::Pixel, "pixel"},
  }};
};

template <>
struct NameTable<VectorFormat> {
  static constexpr std::array<std::pair<VectorFormat, const char*>, 5> entries{{
      {VectorFormat::Ps, "ps"},
      {VectorFormat::Eps, "eps"},
      {VectorFormat::Pdf, "pdf"},
      {VectorFormat::Tex, "tex"},
      {VectorFormat::Svg, "svg"},
  }};
};

template <>
struct NameTable<Embedding> {
  static constexpr std::array<std::pair<Embedding, const char*>, 3> entries{{
      {Embedding::Inherit, "inherit"},
      {Embedding::Modify, "modify"},
      {Embedding::Replace, "replace"},
  }};
};

// ids3d()'s type column for what is not a shape (a shape shows its kind).
template <>
struct NameTable<ObjectType> {
  static constexpr std::array<std::pair<ObjectType, const char*>, 5> entries{{
      {ObjectType::Shape, "shape"},
      {ObjectType::Light, "light"},
      {ObjectType::BBox, "bboxdeco"},
      {ObjectType::Background, "background"},
      {ObjectType::Subscene, "subscene"},
  }};
};

namespace detail {
// Throws std::invalid_argument "unknown <argument> '<name>'; one of a, b, c".
[[noreturn]] void unknownName(const std::string& name, const char* argument,
                              const std::vector<const char*>& choices);
// A value missing from its table: a bug in this file, not the user's.
[[noreturn]] void unnamedValue();
}  // namespace detail

// R's name of `value`.
template <typename E>
const char* name(E value) {
  for (const auto& [v, n] : NameTable<E>::entries) {
    if (v == value) return n;
  }
  detail::unnamedValue();
}

// The value R's `name` stands for, among `allowed` (an entry point that takes
// only part of an enum; its error lists only those). `argument` is the R
// argument the name came in, which the error names.
template <typename E>
E parse(const std::string& name, const char* argument, const std::vector<E>& allowed) {
  std::vector<const char*> choices;
  for (E v : allowed) {
    const char* n = model::name(v);
    if (name == n) return v;
    choices.push_back(n);
  }
  detail::unknownName(name, argument, choices);
}

// The same among every value of E.
template <typename E>
E parse(const std::string& name, const char* argument) {
  std::vector<E> all;
  for (const auto& entry : NameTable<E>::entries) all.push_back(entry.first);
  return parse(name, argument, all);
}

}  // namespace model
}  // namespace rglvtk
