#pragma once
#include <memory>

#include "model/Material.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// The RGBA image a texture of type `type` multiplies a shape's colour with,
// built as OpenGL builds a texture of the matching internal format from the
// file's pixels and applies it in GL_MODULATE mode, as classic RGL did:
//
//   textype            colour              alpha
//   "rgb"              image RGB           material's (image alpha ignored)
//   "rgba"             image RGB           image alpha
//   "alpha"            material's          image alpha; a grey image's grey
//   "luminance"        image red (grey)    material's
//   "luminance.alpha"  image red (grey)    image alpha
//
// OpenGL takes a colour image's red component as its luminance. An image
// without alpha counts as opaque, except that "alpha" reads a grey image's
// grey as alpha (RGL loads such a file as one channel). The result has
// channels == 4 and converting it again changes nothing.
std::shared_ptr<const Image> textureImage(const std::shared_ptr<const Image>& file, TexType type);

// Whether any texel of a texture image is not fully opaque.
bool translucentTexels(const Image& image);

// The minification filter OpenGL uses: RGL asks for a mipmap filter only with
// texmipmap = TRUE; without mipmaps any filter but "nearest" is linear.
TexFilter effectiveMinFilter(const Material& material);
// Whether the texture needs mipmap levels built.
bool usesMipmaps(const Material& material);

}  // namespace model
}  // namespace rglvtk
