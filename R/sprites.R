#' Sprites
#'
#' Adds classic RGL's sprites to the current device's scene (a device is
#' opened if none is): squares that always face the viewer, parallel to the
#' screen, centred at `x, y, z`. As in RGL, `radius` is the side of the
#' square in data units (the default draws 1 by 1 squares), so sprites
#' shrink with distance in a perspective view; the scene's bounds hold each
#' square however it turns. `radius`, `color` and `alpha` are recycled, one
#' value per sprite. A sprite with a missing or infinite centre or radius is
#' dropped.
#'
#' A `texture` spans each square, its image upright. Classic particle
#' effects use a grey radial image as alpha: `textype = "alpha"` keeps the
#' colour of the material and takes the image's grey as its opacity, and
#' `alpha` lowers it further; translucent sprites blend correctly in any
#' order (depth peeling, see [rgl.quality()]). rglvtk ships such an image as
#' `system.file("textures", "particle.png", package = "rglvtk")`.
#'
#' Sprites are lit like other shapes unless `lit = FALSE`, with their normal
#' pointing at the viewer (RGL drew them the same way); `lit = FALSE` shows
#' the colours as given, which is what particle scripts usually ask for.
#'
#' @inheritParams rgl.primitives
#' @param radius Sides of the squares, recycled; finite and >= 0.
#' @param ... Material arguments, see [rgl.material()]: `color` and `alpha`
#'   are recycled over the sprites; `texture`, `textype` and the texture
#'   filters apply.
#' @return The id of the new shape, invisibly.
#' @seealso [rgl.spheres()], [rgl.material()]
#' @examples
#' rgl.open(width = 200, height = 200, offscreen = TRUE)
#' # Plain squares:
#' rgl.sprites(c(-1, 1, 0), c(0, 0, 1), c(0, 0, 0), color = c("red", "green", "blue"),
#'             lit = FALSE)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' # A particle cloud:
#' rgl.clear()
#' rgl.sprites(rnorm(300), rnorm(300), rnorm(300), color = rainbow(300),
#'             lit = FALSE, alpha = 0.3, textype = "alpha",
#'             texture = system.file("textures", "particle.png", package = "rglvtk"))
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.sprites <- function(x, y = NULL, z = NULL, radius = 1, ...) {
  xyz <- check_xyz(x, y, z)
  radius <- check_radius(radius)
  material <- material_from_dots(...)
  ensure_device()
  invisible(vtk_call(rglvtk_sprites_add, xyz$x, xyz$y, xyz$z, radius, material$color,
                     material$alpha, material, c(0.5, 0.5, 0.5), integer(), 0.25, FALSE, FALSE))
}


#' Particles
#'
#' rgl 1.x's `particles3d()`: [sprites3d()] with the soft round particle
#' texture rglvtk ships (`system.file("textures", "particle.png", package =
#' "rglvtk")`) as alpha, unlit, at alpha 0.2 -- a cloud of glowing dots.
#' Any of those can be changed through `...`.
#'
#' @inheritParams sprites3d
#' @param ... Further arguments of [sprites3d()] and material arguments.
#' @return The id of the new shape, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' bg3d("black")
#' particles3d(rnorm(300), rnorm(300), rnorm(300), color = rainbow(300))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
particles3d <- function(x, y = NULL, z = NULL, radius = 1, ...) {
  args <- list(...)
  defaults <- list(lit = FALSE, alpha = 0.2, textype = "alpha",
                   texture = system.file("textures", "particle.png", package = "rglvtk"))
  given <- names(args)
  if (!is.null(given) && "col" %in% given) given[given == "col"] <- "color"
  args <- c(args, defaults[setdiff(names(defaults), given)])
  do.call(sprites3d, c(list(x, y, z, radius = radius), args))
}
