#' 3D scatter plots, the rgl 1.x way
#'
#' rgl 1.x's `plot3d()` default method, a 3D analogue of
#' [graphics::plot.default()]: unless `add = TRUE` it starts a new plot (as
#' [next3d()]: the current subscene's shapes and bounding box are cleared),
#' draws the data, and decorates it with [decorate3d()] (axes on the
#' bounding box, axis labels, `main` and `sub`; `decorate = FALSE` for
#' none). Coordinates are taken as [grDevices::xyz.coords()] takes them (a
#' matrix, a data frame, a list, a formula `z ~ x + y`), and the axis
#' labels default to theirs (the deparsed arguments, or the column names).
#' Missing values are skipped.
#'
#' `type` is `"p"` (points of `size` pixels), `"s"` (spheres), `"l"` (a
#' line through the points in order, `lwd` wide), `"h"` (a segment from `z =
#' 0` to each point) or `"n"` (nothing: only the box is set up). Spheres
#' have radius `radius`, by default `avgscale * size / 60` where `avgscale`
#' is the root mean square of the data's three extents (with `add = TRUE`
#' the current bounding box's too; with limits, the limits'), so the default
#' size 3 gives about 1/20 of the plot.
#'
#' With `aspect = TRUE` (the default for a new plot) the box is shown as a
#' cube ([aspect3d()] with ratios 1); a ratio or `"iso"` goes to
#' [aspect3d()]; `FALSE` leaves the scale.
#'
#' With `xlim`, `ylim` or `zlim` (`NA` ends are ignored), or
#' `forceClipregion = TRUE`, the data is drawn in a new subscene (named
#' `"clipregion"` in the result) that inherits the current one's viewport,
#' projection and model, with clip planes at the limits; the decorations
#' reach the limits.
#'
#' `plot3d()` of a function draws it with [persp3d()].
#'
#' @param x,y,z Coordinates, see Description; for the function method a
#'   function.
#' @param xlab,ylab,zlab Axis labels; by default the coordinates'.
#' @param type `"p"`, `"s"`, `"l"`, `"h"` or `"n"`.
#' @param col Colours of the items (by default the material's first).
#' @param size Point size in pixels (by default the material's); for
#'   spheres, see Description.
#' @param lwd Line width in pixels for `"l"` and `"h"`.
#' @param radius Radius of spheres, in data units.
#' @param add Whether to add to the current plot.
#' @param aspect `TRUE`, `FALSE`, `"iso"` or a ratio, see Description.
#' @param xlim,ylim,zlim Clipping limits, or `NULL`.
#' @param forceClipregion Whether to make the clip subscene without limits.
#' @param decorate Whether to add axes and labels ([decorate3d()]).
#' @param ... Material arguments (see [material3d()]) and the [decorate3d()]
#'   arguments `main`, `sub`, `box`, `axes`, `top`, `expand` and `tag`.
#' @return The ids of the objects made, named by role (`data`, `clipregion`,
#'   `clipplanes`, `axes`, `xlab`, ...), invisibly.
#' @seealso [persp3d()], [decorate3d()], [points3d()], [spheres3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- sort(rnorm(200))
#' y <- rnorm(200)
#' z <- rnorm(200) + atan2(x, y)
#' ids <- plot3d(x, y, z, col = rainbow(200))
#' names(ids)
#' plot3d(x, y, z, type = "s", col = "red", add = TRUE, radius = 0.05)
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @method plot3d default
#' @rdname plot3d.default
#' @export
plot3d.default <- function(x, y = NULL, z = NULL, xlab = NULL, ylab = NULL, zlab = NULL,
                           type = "p", col = material3d("color")[1], size = material3d("size"),
                           lwd = material3d("lwd"), radius = avgscale * size / 60, add = FALSE,
                           aspect = !add, xlim = NULL, ylim = NULL, zlim = NULL,
                           forceClipregion = FALSE, decorate = !add, ...) {
  check_flag(add, "add")
  check_flag(decorate, "decorate")
  check_flag(forceClipregion, "forceClipregion")
  type <- check_plot_type(type)
  labels <- list(x = if (!missing(x)) deparse1(substitute(x)),
                 y = if (!missing(y)) deparse1(substitute(y)),
                 z = if (!missing(z)) deparse1(substitute(z)))
  if (missing(x)) stop_arg("x", "must hold coordinates")
  xyz <- plot_coords(x, y, z, labels)
  if (!is.null(xlab)) xyz$xlab <- xlab
  if (!is.null(ylab)) xyz$ylab <- ylab
  if (!is.null(zlab)) xyz$zlab <- zlab
  for (lim in list(list(xlim, "xlim"), list(ylim, "ylim"), list(zlim, "zlim"))) {
    check_limits(lim[[1]], lim[[2]])
  }
  if (!is.logical(aspect)) check_aspect(aspect) else check_flag(aspect, "aspect")
  split <- split_plot_dots(list(...))
  ensure_device3d()
  # Everything checked before the old plot goes: a bad argument changes nothing.
  check_colors(col, "col")
  size <- check_number(size, "size", min = 0)
  if (!is.numeric(lwd) || length(lwd) != 1L || !is.finite(lwd) || lwd <= 0) {
    stop_arg("lwd", "must be a single number greater than 0")
  }
  material_for(merge_material3d(device_state()$material, split$material))
  if (type == "s" && missing(radius)) {
    values <- list(xyz$x, xyz$y, xyz$z)
    if (add) {
      bbox <- par3d("bbox")
      if (all(is.finite(bbox)) && bbox[2] > bbox[1]) {
        values <- lapply(1:3, function(k) c(values[[k]], bbox[2 * k - 1:0]))
      }
    } else {
      limits <- list(xlim, ylim, zlim)
      for (k in 1:3) if (!is.null(limits[[k]])) values[[k]] <- limits[[k]]
    }
    extents <- vapply(values, function(v) {
      r <- suppressWarnings(range(v, na.rm = TRUE, finite = TRUE))
      if (all(is.finite(r))) diff(r) else 0
    }, numeric(1))
    avgscale <- sqrt(sum(extents^2) / 3)
  }
  if (type == "s") radius <- check_radius(radius)
  if (decorate) {
    check_title_labels(c(xyz[c("xlab", "ylab", "zlab")], split$decorate[c("main", "sub")]))
  }
  if (!add) next3d()
  result <- integer()
  saved <- currentSubscene3d()
  clip <- clip_region(xlim, ylim, zlim, forceClipregion)
  result <- c(result, clip)
  data_call <- function(f, ...) do.call(f, c(list(...), split$material))
  x <- xyz$x
  y <- xyz$y
  z <- xyz$z
  data <- switch(type,
    p = data_call(points3d, x, y, z, color = col, size = size),
    s = data_call(spheres3d, x, y, z, radius = radius, color = col),
    l = data_call(lines3d, x, y, z, color = col, lwd = lwd),
    h = data_call(segments3d, rep(x, each = 2), rep(y, each = 2), as.vector(rbind(0, z)),
                  color = rep(col, each = 2), lwd = lwd),
    n = if (!add && length(x)) {
      segments3d(rep(range(x, na.rm = TRUE), c(2, 2)), rep(range(y, na.rm = TRUE), c(2, 2)),
                 rep(range(z, na.rm = TRUE), c(2, 2)))
    })
  if (length(data)) result <- c(result, data = data)
  useSubscene3d(saved)
  if (decorate) {
    result <- c(result, do.call(decorate3d, c(list(xlab = xyz$xlab, ylab = xyz$ylab,
                                                   zlab = xyz$zlab, aspect = aspect, xlim = xlim,
                                                   ylim = ylim, zlim = zlim), split$decorate)))
  }
  invisible(result)
}

#' @rdname plot3d.default
#' @method plot3d function
#' @export
plot3d.function <- function(x, ...) persp3d(x, ...)

check_plot_type <- function(type) {
  types <- c("p", "s", "l", "h", "n")
  if (!is.character(type) || length(type) != 1L || is.na(type) || !type %in% types) {
    stop_arg("type", sprintf('must be one of %s, not %s', paste0('"', types, '"', collapse = ", "),
                             if (is.character(type) && length(type) == 1L) sprintf('"%s"', type)
                             else "that"))
  }
  type
}

# xyz.coords() with plot3d()'s labels: the deparsed arguments, or those the
# coordinates carry (column names, a formula's terms); checked as the *3d
# shape functions check them.
plot_coords <- function(x, y, z, labels) {
  if (!inherits(x, "formula")) check_xyz(x, y, z, recycle = TRUE)
  xyz <- grDevices::xyz.coords(x, y, z, xlab = labels$x, ylab = labels$y, zlab = labels$z,
                               recycle = TRUE)
  for (k in c("x", "y", "z")) xyz[[k]] <- as.double(xyz[[k]])
  xyz
}

# plot3d()'s `...`: decorate3d()'s own arguments and material arguments.
split_plot_dots <- function(dots) {
  deco <- c("main", "sub", "box", "axes", "top", "expand", "tag")
  given <- names(dots)
  if (length(dots) && (is.null(given) || any(!nzchar(given)))) {
    stop("plot3d() takes named material and decoration arguments in '...'", call. = FALSE)
  }
  is_deco <- given %in% deco
  # The tag goes to the data as well as to the decorations (as in rgl).
  list(decorate = dots[is_deco], material = dots[!is_deco | given == "tag"])
}

# rgl's clip region: a subscene inheriting the current one's viewport,
# projection and model, with clip planes at the finite limits; its ids
# (named clipregion, clipplanes), or none without limits and force.
clip_region <- function(xlim, ylim, zlim, force) {
  if (!force && !length(c(xlim, ylim, zlim))) return(integer())
  result <- c(clipregion = newSubscene3d("inherit", "inherit", "inherit"))
  normals <- matrix(numeric(), 0, 3)
  offsets <- numeric()
  limits <- list(xlim, ylim, zlim)
  for (k in 1:3) {
    lim <- limits[[k]]
    if (!length(lim)) next
    n <- c(0, 0, 0)
    n[k] <- 1
    normals <- rbind(normals, n, -n)
    offsets <- c(offsets, -lim[1], lim[2])
  }
  keep <- is.finite(offsets)
  if (any(keep)) {
    result <- c(result, clipplanes = clipplanes3d(normals[keep, , drop = FALSE],
                                                  d = offsets[keep]))
  }
  result
}
