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
#'   fills each face with its first vertex's colour.
#' @param texture Path of a PNG file, or `NULL`. Primitive shapes ignore it.
#' @param front,back How the front (counter-clockwise) and back sides of faces
#'   are drawn: `"fill"`, `"line"`, `"point"` or `"cull"` (not drawn); the
#'   longer `"filled"`, `"lines"`, `"points"`, `"culled"` and any unique
#'   abbreviation work too. Points and lines ignore them.
#' @param size Point size and line width in pixels (> 0).
#' @param fog Whether fog (see the background) affects the shape.
#' @section Classic RGL:
#' The thesis prints the default colour `"#666699"`; every RGL release
#' shipped `"white"` (points in `"#666699"` are nearly invisible on the
#' default black background). rglvtk follows RGL as shipped.
#' @return A list with the checked material: colours as a 3-row matrix of
#'   components in \[0, 1\], the other parameters normalised.
#' @examples
#' str(rgl.material(color = c("red", "blue"), alpha = 0.5, front = "lines"))
#' @export
rgl.material <- function(color = "white", lit = TRUE, ambient = "#000000",
                         specular = "#FFFFFF", emission = "#000000", shininess = 50,
                         alpha = 1, smooth = TRUE, texture = NULL, front = "fill",
                         back = "fill", size = 1, fog = TRUE) {
  if (!is.null(texture)) {
    texture <- check_string(texture, "texture")
    if (!file.exists(texture)) stop_arg("texture", sprintf("names no file: \"%s\"", texture))
  }
  list(
    color = check_colors(color, "color"),
    alpha = check_alpha(alpha),
    lit = check_flag(lit, "lit"),
    ambient = check_colors(ambient, "ambient", single = TRUE)[, 1],
    specular = check_colors(specular, "specular", single = TRUE)[, 1],
    emission = check_colors(emission, "emission", single = TRUE)[, 1],
    shininess = check_number(shininess, "shininess", 0, 128),
    smooth = check_flag(smooth, "smooth"),
    texture = if (is.null(texture)) "" else normalizePath(texture),
    front = check_face_style(front, "front"),
    back = check_face_style(back, "back"),
    size = check_size(size),
    fog = check_flag(fog, "fog")
  )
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
  known <- names(formals(rgl.material))
  given <- names(args)
  if (length(args) && (is.null(given) || any(!nzchar(given)))) {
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
  names(args) <- known[hit]
  do.call(rgl.material, args)
}
