#' Lines and planes that span the scene; clip planes
#'
#' Classic RGL's mathematical lines and planes, drawn where they cross the
#' bounding box of the other shapes (the box that [rgl.scene()] reports as
#' `bounds`): they follow the box as shapes come and go, and do not enlarge it.
#' Clip planes cut every shape of the scene.
#'
#' `rgl.abclines()` draws the lines through the points `x, y, z` along the
#' directions `a, b, c` (the parametrisation `(x, y, z) + s * (a, b, c)`);
#' points and directions are recycled to the longer of the two. They are drawn
#' as [rgl.lines()] draws its segments; `color` and `alpha` are one per line.
#'
#' `rgl.planes()` draws the planes `a x + b y + c z + d = 0`: `(a, b, c)` is
#' the normal and the front side (see `front` and `back` in [rgl.material()]),
#' and lit planes are shaded with it. Normals and `d` are recycled to the
#' longer; `color` and `alpha` are one per plane.
#'
#' `rgl.clipplanes()` removes from every shape of the scene (those added
#' before it and after it, but not the bounding-box decoration, texts or the
#' background) everything where `a x + b y + c z + d < 0`, cutting through
#' faces, lines and spheres (which are drawn as meshes while clip planes are
#' present). The scene's bounding box, which the view frames and lines and
#' planes span, shrinks to the part that is kept, as in rgl. A scene holds at
#' most 6 clip planes (VTK's limit).
#'
#' All three put one object on the shapes stack ([rgl.ids()] kinds
#' `"abclines"`, `"planes"` and `"clipplanes"`) that [rgl.pop()] removes. A
#' line or plane with a missing or infinite coefficient, or a zero direction
#' or normal, is dropped; lines and planes that miss the box are not drawn.
#'
#' @param x,y,z Points on the lines, as [grDevices::xyz.coords()] takes them
#'   (with `recycle = TRUE`, as classic RGL: `rgl.abclines(0, 0, 0, ...)` and
#'   `rgl.abclines(1:3, 0, 0, ...)` work).
#' @param a,b,c Directions of the lines (`rgl.abclines()`) or normals of the
#'   planes (`rgl.planes()`, `rgl.clipplanes()`), in the same forms: three
#'   vectors, recycled, or a matrix, list or data frame in `a`.
#' @param d Offsets of the planes.
#' @param ... Material arguments, see [rgl.material()].
#' @return The id of the new object, invisibly.
#' @seealso [rgl.lines()], [rgl.triangles()]
#' @examples
#' rgl.open(width = 256, height = 256, offscreen = TRUE)
#' x <- rnorm(100)
#' y <- rnorm(100)
#' z <- 0.2 * x - 0.3 * y + rnorm(100, sd = 0.3)
#' rgl.spheres(x, y, z, radius = 0.08, color = "red")
#' # The axes through the origin, and the regression plane z = b0 + b1 x + b2 y:
#' rgl.abclines(0, 0, 0, a = diag(3), color = "grey70")
#' fit <- coef(lm(z ~ x + y))
#' rgl.planes(fit[["x"]], fit[["y"]], -1, fit[["(Intercept)"]], color = "steelblue",
#'            alpha = 0.5)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' # Keep only what lies at x >= 0:
#' rgl.clipplanes(1, 0, 0, 0)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.ids()
#' rgl.close()
#' @name rgl.planes
NULL

#' @rdname rgl.planes
#' @export
rgl.abclines <- function(x, y = NULL, z = NULL, a, b = NULL, c = NULL, ...) {
  add_abclines(x, y, z, a, b, c, function() {
    material <- material_from_dots(...)
    ensure_device()
    material
  })
}

# The lines of rgl.abclines() and abclines3d(); `material()` checks the
# material (and opens a device) once the coordinates are checked.
add_abclines <- function(x, y, z, a, b, c, material) {
  base <- check_xyz(x, y, z, recycle = TRUE)
  dir <- check_xyz(a, b, c, names = c("a", "b", "c"), recycle = TRUE)
  if (length(base$x) == 0L) stop_arg("x", "must hold at least one point")
  if (length(dir$x) == 0L) stop_arg("a", "must hold at least one direction")
  material <- material()
  invisible(vtk_call(rglvtk_abclines_add, base$x, base$y, base$z, dir$x, dir$y, dir$z,
                     material$color, material$alpha, material))
}

#' @rdname rgl.planes
#' @export
rgl.planes <- function(a, b = NULL, c = NULL, d = 0, ...) {
  normal <- check_plane_args(a, b, c, d)
  material <- material_from_dots(...)
  ensure_device()
  invisible(vtk_call(rglvtk_planes_add, normal$x, normal$y, normal$z, normal$d,
                     material$color, material$alpha, material))
}

#' @rdname rgl.planes
#' @export
rgl.clipplanes <- function(a, b = NULL, c = NULL, d = 0) {
  normal <- check_plane_args(a, b, c, d)
  ensure_device()
  invisible(vtk_call(rglvtk_clipplanes_add, normal$x, normal$y, normal$z, normal$d))
}
