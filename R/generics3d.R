# The S3 generics of rgl's high-level drawing functions. They live apart from their
# methods because the methods come from different files (plot3d.default in plot3d.R,
# plot3d.mesh3d with the meshes), and a method registered in NAMESPACE needs its
# generic to exist when the namespace loads.

#' @rdname plot3d
#' @export
plot3d <- function(x, ...) UseMethod("plot3d")

#' @rdname persp3d
#' @export
persp3d <- function(x, ...) UseMethod("persp3d")
