#' Primitive shapes: points, line segments, triangles and quadrilaterals
#'
#' Add a shape to the current device's scene (a device is opened if none
#' is). `rgl.points()` draws a point per vertex, `rgl.lines()` a segment per
#' consecutive pair of vertices, `rgl.triangles()` a triangle per three and
#' `rgl.quads()` a quadrilateral per four. Faces whose vertices run counter-
#' clockwise, as seen by the viewer, show their front side.
#'
#' A vertex with a missing or infinite coordinate drops only the point,
#' segment, triangle or quad that uses it; `rgl.scene()` counts what was
#' dropped. So does a coordinate beyond +-1e35, with a warning: the GL
#' draws in single precision (at most 3.4e38), and such a vertex would take
#' the view, and the other shapes, with it.
#'
#' Before a large shape is built the memory it needs is estimated (about
#' 160 bytes a vertex, with VTK's and the GL's copies) and compared with the
#' memory available (MemAvailable, `ulimit -v`, the cgroup's `memory.max`):
#' a request that cannot fit is an error that says how much it needs
#' ("5e7 points ('x', 'y', 'z') need about 8.0 GB of memory, ...") and
#' changes nothing.
#'
#' @param x,y,z Coordinates, as [grDevices::xyz.coords()] takes them: three
#'   vectors, or a matrix, list or data frame in `x`.
#' @param ... Material arguments, see [rgl.material()]: `color` and `alpha`
#'   are recycled over the vertices. And, as classic RGL's `rgl.triangles()`
#'   and `rgl.quads()` took them, `normals` and `texcoords` (one per vertex),
#'   and `indices`, as [triangles3d()] takes them.
#' @return The id of the new shape, invisibly.
#' @seealso [rgl.pop()], [rgl.scene()], [rgl.material()]
#' @examples
#' rgl.open(width = 256, height = 256, offscreen = TRUE)
#' rgl.triangles(c(-1, 1, 0), c(-1, -1, 1), c(0, 0, 0), color = c("red", "green", "blue"))
#' rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(-0.5, 4), color = "grey60", alpha = 0.5)
#' rgl.lines(c(-1, 1), c(0, 0), c(0.1, 0.1), color = "yellow", size = 3)
#' rgl.points(rnorm(50, sd = 0.3), rnorm(50, sd = 0.3), rep(0.2, 50), color = "white",
#'            size = 4, lit = FALSE)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @name rgl.primitives
NULL

#' @rdname rgl.primitives
#' @export
rgl.points <- function(x, y = NULL, z = NULL, ...) {
  add_primitive("points", x, y, z, ...)
}

#' @rdname rgl.primitives
#' @export
rgl.lines <- function(x, y = NULL, z = NULL, ...) {
  add_primitive("lines", x, y, z, ...)
}

#' @rdname rgl.primitives
#' @export
rgl.triangles <- function(x, y = NULL, z = NULL, ...) {
  add_primitive("triangles", x, y, z, ...)
}

#' @rdname rgl.primitives
#' @export
rgl.quads <- function(x, y = NULL, z = NULL, ...) {
  add_primitive("quads", x, y, z, ...)
}

add_primitive <- function(kind, x, y, z, ...) {
  xyz <- check_xyz(x, y, z)
  per <- c(points = 1L, lines = 2L, triangles = 3L, quads = 4L)[[kind]]
  n <- length(xyz$x)
  if (n %% per != 0L) {
    stop(sprintf("rgl.%s needs a multiple of %d vertices, but 'x', 'y' and 'z' have %d",
                 kind, per, n), call. = FALSE)
  }
  parts <- split_primitive_attributes(list(...))
  material <- do.call(material_from_dots, parts$material)
  ensure_device()
  if (length(parts$attributes)) {
    return(invisible(add_with_attributes(kind, paste0("rgl.", kind), xyz, parts$attributes,
                                         material)))
  }
  invisible(vtk_call(rglvtk_shape_add, kind, xyz$x, xyz$y, xyz$z, material$color,
                     material$alpha, material))
}

# Shape and environment functions draw on the current device and open one
# when none is open, as R's graphics functions do.
ensure_device <- function() {
  if (rglvtk_device_cur() == 0L) rgl.open()
  invisible(rglvtk_device_cur())
}
