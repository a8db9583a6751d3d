#' Add the usual decorations to a 3D plot, the rgl 1.x way
#'
#' rgl 1.x's `decorate3d()`, which [plot3d()] and [persp3d()] call: with
#' limits given, an invisible-to-the-eye strut (a segment) that makes the
#' bounding box reach them; the aspect ratio ([aspect3d()], when `aspect`
#' is `TRUE` or a ratio); the axes ([axes3d()] on the bbox, the full box
#' with `box = TRUE`, widened by `expand`); and the titles ([title3d()]:
#' the axis labels floating by the ticks, `main` and `sub` fixed).
#'
#' @param xlim,ylim,zlim Limits the box must reach, or `NULL`.
#' @param xlab,ylab,zlab Axis labels (`NULL` for none).
#' @param box,axes Whether to draw the full box, and the axes.
#' @param main,sub Title and subtitle, or `NULL`.
#' @param top rgl brings the window to the top; rglvtk's windows are
#'   raised when shown, so this is only checked.
#' @param aspect `TRUE` (1 : 1 : 1), `FALSE` (unchanged), or a ratio for
#'   [aspect3d()].
#' @param expand How much wider than the data the decoration's box is.
#' @param tag The tag of the objects made (see [tagged3d()]); by default
#'   the persistent material's.
#' @param ... Ignored, as in rgl (so that [plot3d()] can pass everything).
#' @return The ids of the objects added, invisibly.
#' @seealso [plot3d()], [axes3d()], [title3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' triangles3d(c(0, 1, 0.5), c(0, 0, 1), c(0, 0.5, 1), color = "red")
#' decorate3d(main = "A triangle")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
decorate3d <- function(xlim = NULL, ylim = NULL, zlim = NULL, xlab = "x", ylab = "y",
                       zlab = "z", box = TRUE, axes = TRUE, main = NULL, sub = NULL, top = TRUE,
                       aspect = FALSE, expand = 1.03, tag = material3d("tag"), ...) {
  check_flag(box, "box")
  check_flag(axes, "axes")
  check_flag(top, "top")
  tag <- check_tag(tag)
  for (lim in list(list(xlim, "xlim"), list(ylim, "ylim"), list(zlim, "zlim"))) {
    check_limits(lim[[1]], lim[[2]])
  }
  expand <- check_number(expand, "expand")
  if (expand <= 0) stop_arg("expand", "must be greater than 0")
  if (is.logical(aspect)) {
    check_flag(aspect, "aspect")
    autoscale <- aspect
    aspect <- c(1, 1, 1)
  } else {
    check_aspect(aspect)
    autoscale <- TRUE
  }
  ensure_device3d()
  result <- integer()
  if (length(c(xlim, ylim, zlim))) {
    ranges <- data_ranges()
    if (is.null(xlim)) xlim <- ranges$lim[[1]]
    if (is.null(ylim)) ylim <- ranges$lim[[2]]
    if (is.null(zlim)) zlim <- ranges$lim[[3]]
    ends <- c(1, 1, 2, 2)
    result <- c(result, strut = segments3d(xlim[ends], ylim[ends], zlim[ends], tag = tag))
  }
  if (autoscale) aspect3d(aspect)
  if (axes) result <- c(result, axes = axes3d(box = box, expand = expand, tag = tag))
  result <- c(result, title3d(xlab = xlab, ylab = ylab, zlab = zlab, main = main, sub = sub,
                              tag = tag))
  invisible(result)
}

#' Set the aspect ratios of the current plot, the rgl 1.x way
#'
#' rgl 1.x's `aspect3d()`: sets [par3d()]'s `scale` so that the data's box
#' is shown with sides in the ratio `x : y : z` (with ratios 1, as a cube),
#' its mean size kept: each axis is scaled by its ratio times the root mean
#' square of the three extents, divided by its own extent (an axis without
#' extent counts as 1). `"iso"` (partial matching) shows all three at the
#' same scale (`scale = c(1, 1, 1)`). As in rgl, spheres stay round where
#' they are drawn, so their extent along an axis is their radius over that
#' axis's scale: the box changes with the scale, and `aspect3d()` repeats
#' the calculation (at most 5 times) until the scale settles.
#'
#' @param x The x ratio, all three ratios, or `"iso"`.
#' @param y,z The y and z ratios, when `x` is a single number.
#' @return The previous `par3d("scale")`, invisibly (as a list, as
#'   [par3d()] returns it).
#' @seealso [par3d()], [plot3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' points3d(c(0, 1), c(0, 2), c(0, 3))
#' aspect3d(1, 1, 0.5)
#' par3d("scale")
#' aspect3d("iso")
#' close3d()
#' @export
aspect3d <- function(x, y = NULL, z = NULL) {
  if (missing(x)) stop_arg("x", 'must be ratios or "iso"')
  if (is.character(x)) {
    if (length(x) != 1L || is.na(x) || !identical(pmatch(x, "iso"), 1L)) {
      stop_arg("x", sprintf('must be ratios or "iso", not "%s"', paste(x, collapse = " ")))
    }
    ensure_device3d()
    return(par3d(scale = c(1, 1, 1)))
  }
  ratio <- if (is.null(y) && is.null(z)) {
    check_aspect(x, "x")
    rep_len(as.double(x), 3)
  } else {
    vapply(list(list(x, "x"), list(y, "y"), list(z, "z")), function(a) {
      check_number(a[[1]], a[[2]])
    }, numeric(1))
  }
  if (any(ratio <= 0)) stop_arg(if (is.null(y)) "x" else "x', 'y' and 'z", "must be > 0")
  ensure_device3d()
  # Spheres keep their radius in the scaled space, so their extent (and the
  # box) changes with the scale: repeated until the scale settles, as rgl does.
  argument <- if (is.null(y) && is.null(z)) "'x'" else "'x', 'y', 'z'"
  first <- par3d("scale")
  for (i in 1:5) {
    bbox <- par3d("bbox")
    extent <- c(bbox[2] - bbox[1], bbox[4] - bbox[3], bbox[6] - bbox[5])
    extent[!is.finite(extent) | extent <= 0] <- 1
    mean_extent <- sqrt(sum(extent^2) / 3)
    scale <- ratio * mean_extent / extent
    if (any(!is.finite(scale))) {
      if (i > 1) break  # keep the last scale that could be drawn
      stop(sprintf("%s give a scale that is not finite: c(%s)", argument,
                   paste(format(scale), collapse = ", ")), call. = FALSE)
    }
    old <- par3d("scale")
    apply_par3d(list(scale = scale), argument = argument)
    if (isTRUE(all.equal(scale, old))) break
  }
  invisible(list(scale = first))
}

check_aspect <- function(aspect, name = "aspect") {
  if (is.character(aspect) && length(aspect) == 1L && !is.na(aspect) &&
      identical(pmatch(aspect, "iso"), 1L)) {
    return(invisible(aspect))
  }
  if (!is.numeric(aspect) || !length(aspect) %in% 1:3 || anyNA(aspect) ||
      any(!is.finite(aspect)) || any(aspect <= 0)) {
    stop_arg(name, "must be TRUE, FALSE, \"iso\" or 1 to 3 ratios > 0")
  }
  invisible(aspect)
}

check_limits <- function(lim, name) {
  if (is.null(lim)) return(invisible(NULL))
  if (!(is.numeric(lim) || all(is.na(lim))) || length(lim) != 2L) {
    stop_arg(name, "must be NULL or 2 numbers (NA for none)")
  }
  invisible(lim)
}
