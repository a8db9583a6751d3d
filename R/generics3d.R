# The S3 generics of rgl's high-level drawing functions. They live apart from their
# methods because the methods come from different files (plot3d.default in plot3d.R,
# plot3d.mesh3d with the meshes), and a method registered in NAMESPACE needs its
# generic to exist when the namespace loads.

#' Scatter plots and other high-level 3D plots
#'
#' `plot3d()` is generic; see its methods for what it draws.
#' @param x What to plot.
#' @param ... Passed to the method.
#' @rdname plot3d
#' @export
plot3d <- function(x, ...) UseMethod("plot3d")

#' Surface plots
#'
#' `persp3d()` is generic; see its methods for what it draws.
#' @rdname persp3d
#' @inheritParams plot3d
#' @export
persp3d <- function(x, ...) UseMethod("persp3d")
