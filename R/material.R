#' Appearance of shapes
#'
#' Describes how a shape looks. Every shape function takes these as its `...`
#' arguments; each call starts from the defaults shown here, so nothing
#' persists from one call to the next. Called directly, `rgl.material()`
#' checks its arguments and returns the complete material as a list.
#'
#' Lit shapes follow OpenGL's lighting model: the colour is the diffuse
#' component, and a light's ambient colour multiplies `ambient`, which adds
#' to `emission` and the diffuse and specular terms. There is no global
#' ambient light. Unlit shapes show their colours as given.
#'
#' @param color Colours, recycled over the vertices (points, lines, triangles,
#'   quads). Anything [grDevices::col2rgb()] accepts; alpha written into a
#'   colour is ignored: use `alpha`.
#' @param lit Whether lighting is computed.
#' @param ambient,specular,emission Single colours of the material's ambient,
#'   specular and emissive components.
#' @param shininess Specular exponent, 0 to 128.
#' @param alpha Opacities in \[0, 1\], recycled like `color`; below 1 the shape
#'   is translucent.
#' @param smooth `TRUE` interpolates colours across faces (Gouraud); `FALSE`
#'   fills each face with its last vertex's colour (OpenGL's provoking
#'   vertex, as RGL shipped it; the thesis prints the first).
#' @param texture Path of a PNG file (a regular file), or `NULL`. Spheres, surfaces, sprites and the
#'   background sphere take it; points, lines, triangles and quads ignore it.
#'   A file is decoded once for every shape that uses it (again only when the
#'   file changes), and shapes with the same file, textype and filters share
#'   one texture in the GL. The size the file declares is checked against the
#'   memory available before it is decoded.
#' @param front,back How the front (counter-clockwise) and back sides of faces
#'   are drawn: `"fill"`, `"line"`, `"point"` or `"cull"` (not drawn); the
#'   longer `"filled"`, `"lines"`, `"points"`, `"culled"` and any unique
#'   abbreviation work too. Points and lines ignore them.
#' @param size Point size and line width in pixels (> 0).
#' @param fog Whether fog (see the background) affects the shape.
#' @param textype What the texture image defines, as in classic RGL (after
#'   OpenGL's texture formats); the texture multiplies the shape's (lit) colour
#'   and alpha:
#'   * `"rgb"`: the colour; the image's alpha is ignored;
#'   * `"rgba"`: colour and alpha;
#'   * `"alpha"`: only the alpha, the colour stays the material's (a grey image
#'     without alpha gives its grey as alpha, as for RGL's particle textures);
#'   * `"luminance"`: a grey level (the image's red, OpenGL's luminance), alpha
#'     stays the material's;
#'   * `"luminance.alpha"`: grey level and the image's alpha.
#'
#'   Texels with alpha below 1 make the shape translucent.
#' @param texmipmap Whether mipmaps (the image at halved sizes) are built, for
#'   the mipmap minification filters.
#' @param texminfilter How a texture drawn smaller than its image is sampled:
#'   `"nearest"`, `"linear"`, or, with `texmipmap = TRUE`,
#'   `"nearest.mipmap.nearest"`, `"nearest.mipmap.linear"`,
#'   `"linear.mipmap.nearest"` or `"linear.mipmap.linear"` (RGL's order of
#'   rising quality). As in RGL, a mipmap filter without `texmipmap = TRUE` is
#'   `"linear"`, and `texmipmap = TRUE` with `"linear"` or `"nearest"` uses
#'   only the full-size image.
#' @param texmagfilter How a texture drawn larger than its image is sampled:
#'   `"nearest"` (the nearest texel: blocks) or `"linear"` (interpolated).
#' @param tag A single string stored with the shape (rgl 1.x's tag, empty by
#'   default): [tagged3d()], [ids3d()]`(tags = TRUE)` and [pop3d()]`(tag = )`
#'   find shapes by it; nothing draws with it.
#' @section Classic RGL:
#' The thesis prints the default colour `"#666699"`; every RGL release
#' shipped `"white"` (points in `"#666699"` are nearly invisible on the
#' default black background). rglvtk follows RGL as shipped.
#' @return A list with the checked material: colours as a 3-row matrix of
#'   components in \[0, 1\], the other parameters normalised.
#' @examples
#' str(rgl.material(color = c("red", "blue"), alpha = 0.5, front = "lines"))
#' # A grey particle image as the alpha of white sprites, blended:
#' particle <- system.file("textures", "particle.png", package = "rglvtk")
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' rgl.sprites(rnorm(30), rnorm(30), rnorm(30), color = "white", lit = FALSE,
#'             texture = particle, textype = "alpha", alpha = 0.5)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.material <- function(color = "white", lit = TRUE, ambient = "#000000",
                         specular = "#FFFFFF", emission = "#000000", shininess = 50,
                         alpha = 1, smooth = TRUE, texture = NULL, front = "fill",
                         back = "fill", size = 1, fog = TRUE,
                         textype = "rgb", texmipmap = FALSE, texminfilter = "linear",
                         texmagfilter = "linear", tag = "") {
  if (!is.null(texture)) texture <- check_texture(texture)
  list(
    color = check_colors(color, "color"),
    alpha = check_alpha(alpha),
    lit = check_flag(lit, "lit"),
    ambient = check_colors(ambient, "ambient", single = TRUE)[, 1],
    specular = check_colors(specular, "specular", single = TRUE)[, 1],
    emission = check_colors(emission, "emission", single = TRUE)[, 1],
    shininess = check_number(shininess, "shininess", 0, 128),
    smooth = check_flag(smooth, "smooth"),
    texture = if (is.null(texture)) "" else texture,
    front = check_face_style(front, "front"),
    back = check_face_style(back, "back"),
    size = check_size(size),
    fog = check_flag(fog, "fog"),
    textype = check_choice(textype, "textype", texture_types),
    texmipmap = check_flag(texmipmap, "texmipmap"),
    texminfilter = check_choice(texminfilter, "texminfilter", texture_min_filters),
    texmagfilter = check_choice(texmagfilter, "texmagfilter", c("nearest", "linear")),
    # rgl 1.x's tag: stored, not drawn with.
    tag = check_tag(tag)
  )
}

texture_types <- c("rgb", "rgba", "alpha", "luminance", "luminance.alpha")
texture_min_filters <- c("nearest", "linear", "nearest.mipmap.nearest", "nearest.mipmap.linear",
                         "linear.mipmap.nearest", "linear.mipmap.linear")

# rgl's tag: one string (as.character() of what is given, as rgl does);
# NA is refused, "" is no tag.
check_tag <- function(tag, name = "tag") {
  if (is.null(tag) || length(tag) != 1L || is.na(tag) || !is.atomic(tag)) {
    stop_arg(name, "must be a single string")
  }
  enc2utf8(as.character(tag))
}

check_size <- function(size) {
  size <- check_number(size, "size", 0, 1024)
  if (size <= 0) stop_arg("size", "must be greater than 0")
  size
}

# The material of a shape call's `...`, with a clear error for names that
# are not material arguments.
material_from_dots <- function(...) {
  args <- list(...)
  if (length(args)) names(args) <- material_names(names(args), names(formals(rgl.material)))
  do.call(rgl.material, args)
}

# The full names of a call's material arguments `given` among `known`
# (partial matching); unnamed, unknown or repeated ones are errors.
material_names <- function(given, known) {
  if (is.null(given) || any(!nzchar(given))) {
    stop("material arguments must be named (e.g. color = \"red\")", call. = FALSE)
  }
  hit <- pmatch(given, known, duplicates.ok = TRUE)
  twice <- unique(known[hit[!is.na(hit) & duplicated(hit)]])
  if (length(twice)) {
    stop(sprintf("material argument %s given more than once",
                 paste0("'", twice, "'", collapse = ", ")), call. = FALSE)
  }
  if (anyNA(hit)) {
    stop(sprintf("unknown material argument %s; material arguments are %s",
                 paste0("'", given[is.na(hit)], "'", collapse = ", "),
                 paste(known, collapse = ", ")), call. = FALSE)
  }
  known[hit]
}
