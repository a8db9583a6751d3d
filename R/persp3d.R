#' Surface plots, the rgl 1.x way
#'
#' rgl 1.x's `persp3d()` default method: a surface through a grid of
#' points, drawn with [surface3d()] (the material arguments of `...` apply),
#' then, unless `add = TRUE`, decorated with [decorate3d()] (which takes
#' `main`, `sub`, `box`, `axes` and `expand` from `...`). Without `add` it
#' starts a new plot, as [plot3d()] does.
#'
#' The grid is given as in rgl: `x` and `y` increasing vectors with `z` a
#' `length(x)` by `length(y)` matrix; or `x`, `y` and `z` matrices of one
#' shape (a parametric surface, each node at `(x[i, j], y[i, j], z[i,
#' j])`); or a list `x` with components `x`, `y`, `z` (an explicit `z`
#' wins); or `z` alone (`x` and `y` then run over \[0, 1\]). A parametric
#' surface has a node per matrix cell, quads between neighbouring nodes and
#' smooth normals, as rgl's [surface3d()] draws matrices (rglvtk's
#' [surface3d()] itself takes grid vectors only so far).
#'
#' Limits and `forceClipregion` clip the surface as in [plot3d()].
#'
#' @param x,y,z The grid, see Description.
#' @param xlim,ylim,zlim Clipping limits, or `NULL`.
#' @param xlab,ylab,zlab Axis labels; by default the deparsed arguments
#'   (`"X"`, `"Y"`, `"Z"` for those not given).
#' @param add Whether to add to the current plot.
#' @param aspect `TRUE`, `FALSE`, `"iso"` or a ratio, as in [plot3d()].
#' @param forceClipregion Whether to make the clip subscene without limits.
#' @param ... Material arguments and [decorate3d()]'s `main`, `sub`, `box`,
#'   `axes`, `top`, `expand` and `tag`.
#' @return The ids of the objects made (`surface`, the decorations'),
#'   invisibly.
#' @seealso [persp3d.function()], [surface3d()], [plot3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- seq(-10, 10, length.out = 30)
#' z <- outer(x, x, function(x, y) { r <- sqrt(x^2 + y^2); 10 * sin(r) / r })
#' persp3d(x, x, z, aspect = c(1, 1, 0.5), col = "lightblue", zlab = "sinc")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @method persp3d default
#' @rdname persp3d.default
#' @export
persp3d.default <- function(x = seq(0, 1, length.out = nrow(z)),
                            y = seq(0, 1, length.out = ncol(z)), z, xlim = NULL, ylim = NULL,
                            zlim = NULL, xlab = NULL, ylab = NULL, zlab = NULL, add = FALSE,
                            aspect = !add, forceClipregion = FALSE, ...) {
  check_flag(add, "add")
  check_flag(forceClipregion, "forceClipregion")
  if (is.null(xlab)) xlab <- if (!missing(x)) deparse1(substitute(x)) else "X"
  if (is.null(ylab)) ylab <- if (!missing(y)) deparse1(substitute(y)) else "Y"
  if (is.null(zlab)) zlab <- if (!missing(z)) deparse1(substitute(z)) else "Z"
  if (missing(z)) {
    if (missing(x)) stop_arg("z", "must be a matrix of heights")
    if (is.list(x)) {
      z <- x$z
      y <- x$y
      x <- x$x
    } else {
      z <- x
      x <- seq(0, 1, length.out = nrow(z))
      if (missing(y)) y <- seq(0, 1, length.out = ncol(z))
    }
  } else if (is.list(x)) {
    y <- x$y
    x <- x$x
  }
  grid <- check_persp_grid(x, y, z)
  for (lim in list(list(xlim, "xlim"), list(ylim, "ylim"), list(zlim, "zlim"))) {
    check_limits(lim[[1]], lim[[2]])
  }
  if (!is.logical(aspect)) check_aspect(aspect) else check_flag(aspect, "aspect")
  dots <- list(...)
  # rgl's normals, texture coordinates and flip go to surface3d(), not the material.
  surface_args <- c("normal_x", "normal_y", "normal_z", "texture_s", "texture_t", "flip")
  given <- dots[intersect(names(dots), surface_args)]
  if (!is.null(given$flip)) check_flag(given$flip, "flip")
  split <- split_plot_dots(dots[setdiff(names(dots), surface_args)])
  ensure_device3d()
  material_for(merge_material3d(device_state()$material, split$material))
  if (!add) {
    check_title_labels(c(list(xlab = xlab, ylab = ylab, zlab = zlab), split$decorate[c("main", "sub")]))
  }
  if (!add) next3d()
  saved <- currentSubscene3d()
  result <- clip_region(xlim, ylim, zlim, forceClipregion)
  surface <- do.call(surface3d, c(list(x, y, z), given, split$material))
  result <- c(result, surface = surface)
  useSubscene3d(saved)
  if (!add) {
    result <- c(result, do.call(decorate3d, c(list(xlim = xlim, ylim = ylim, zlim = zlim,
                                                   xlab = xlab, ylab = ylab, zlab = zlab,
                                                   aspect = aspect), split$decorate)))
  }
  invisible(result)
}

#' Plot a function of two variables, the rgl 1.x way
#'
#' rgl 1.x's `persp3d()` (and `plot3d()`) method for functions. `x` is a
#' vectorised function `f`. By default it is a height `f(x, y)` evaluated
#' on the grid `xvals` by `yvals` (`n` values over `xlim` and `ylim`), with
#' axis labels the names of `f`'s first two arguments and the deparsed
#' `x`. With `slim` or `tlim` (the other then defaults to `c(0, 1)`) it is a
#' parametric surface: `f(s, t)` returns a 3-column matrix of x, y and z
#' over the grid `svals` by `tvals`, labelled by its column names; `xlim`
#' and `ylim`, if given, then clip. `otherargs` are further arguments of
#' `f`. `col` is a colour (or colours, recycled over the grid) or a palette
#' function such as [grDevices::rainbow()], whose 100 colours are then
#' spread over the heights' range. `normal` gives the surface's normals
#' and `texcoords` its texture coordinates: each either a function called
#' with the same arguments as `f` (the grid's points and `otherargs`) or a
#' matrix with a row for each of those points, with 3 columns (x, y, z of
#' the normal) or 2 (s, t). The rest of `...` goes to [persp3d()].
#'
#' @param x A function of two arguments.
#' @param xlim,ylim Ranges of x and y (parametric: clipping limits).
#' @param slim,tlim Ranges of s and t of a parametric surface, or `NULL`.
#' @param n Grid size: one or two numbers.
#' @param xvals,yvals,svals,tvals The grid values (these override the
#'   limits).
#' @param xlab,ylab,zlab Axis labels, see Description.
#' @param col A colour, colours, or a palette function.
#' @param otherargs A list of further arguments of `x`.
#' @param normal,texcoords `NULL`, or a function or matrix giving normals
#'   (3 columns) or texture coordinates (2 columns), see Description.
#' @param ... Passed to [persp3d()].
#' @return What [persp3d()] returns.
#' @seealso [persp3d()], [plot3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' f <- function(x, y) { r <- sqrt(x^2 + y^2); ifelse(r == 0, 10, 10 * sin(r) / r) }
#' plot3d(f, col = colorRampPalette(c("blue", "white", "red")), n = 41,
#'        xlim = c(-10, 10), ylim = c(-10, 10), aspect = c(1, 1, 0.5))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @method persp3d function
#' @export
persp3d.function <- function(x, xlim = c(0, 1), ylim = c(0, 1), slim = NULL, tlim = NULL,
                             n = 101,
                             xvals = seq.int(min(xlim), max(xlim), length.out = n[1]),
                             yvals = seq.int(min(ylim), max(ylim), length.out = n[2]),
                             svals = seq.int(min(slim), max(slim), length.out = n[1]),
                             tvals = seq.int(min(tlim), max(tlim), length.out = n[2]),
                             xlab = NULL, ylab = NULL, zlab = NULL, col = "gray",
                             otherargs = list(), normal = NULL, texcoords = NULL, ...) {
  f <- x
  dots <- list(...)
  # rgl's material name `color` in `...` is the surface's colour, as `col` is.
  if ("color" %in% names(dots)) {
    col <- dots$color
    dots$color <- NULL
  }
  for (given in list(list(normal, "normal"), list(texcoords, "texcoords"))) {
    if (!is.null(given[[1]]) && !is.function(given[[1]]) && !is.matrix(given[[1]])) {
      stop_arg(given[[2]], "must be NULL, a function or a matrix")
    }
  }
  if (!is.numeric(n) || !length(n) %in% 1:2 || anyNA(n) || any(n < 2) || any(n != round(n))) {
    stop_arg("n", "must be one or two whole numbers >= 2")
  }
  if (!is.list(otherargs)) stop_arg("otherargs", "must be a list")
  n <- rep_len(n, 2)
  parametric <- !is.null(slim) || !is.null(tlim)
  if (!parametric) {
    for (v in list(list(xvals, "xvals"), list(yvals, "yvals"))) {
      if (!is.numeric(v[[1]]) || length(v[[1]]) < 2L) stop_arg(v[[2]], "must be at least 2 numbers")
    }
    n1 <- length(xvals)
    n2 <- length(yvals)
    args <- c(list(rep(xvals, n2), rep(yvals, each = n1)), otherargs)
    zvals <- do.call(f, args)
    if (!is.numeric(zvals) || length(zvals) != n1 * n2) {
      stop_arg("x", sprintf("must return %d heights for %d points (a vectorised function)",
                            n1 * n2, n1 * n2))
    }
    zvals <- matrix(zvals, n1, n2)
    argnames <- names(formals(f))
    if (is.null(xlab)) xlab <- if (length(argnames) >= 1L) argnames[1] else "x"
    if (is.null(ylab)) ylab <- if (length(argnames) >= 2L) argnames[2] else "y"
    if (is.null(zlab)) zlab <- deparse1(substitute(x))
    xs <- xvals
    ys <- yvals
  } else {
    if (is.null(slim)) slim <- c(0, 1)
    if (is.null(tlim)) tlim <- c(0, 1)
    for (v in list(list(svals, "svals"), list(tvals, "tvals"))) {
      if (!is.numeric(v[[1]]) || length(v[[1]]) < 2L) stop_arg(v[[2]], "must be at least 2 numbers")
    }
    n1 <- length(svals)
    n2 <- length(tvals)
    args <- c(list(rep(svals, n2), rep(tvals, each = n1)), otherargs)
    all <- do.call(f, args)
    if (!is.numeric(all) || !is.matrix(all) || ncol(all) != 3L || nrow(all) != n1 * n2) {
      stop_arg("x", sprintf("must return a %d x 3 matrix of x, y, z for a parametric surface",
                            n1 * n2))
    }
    xs <- matrix(all[, 1], n1, n2)
    ys <- matrix(all[, 2], n1, n2)
    zvals <- matrix(all[, 3], n1, n2)
    if (!is.null(cn <- colnames(all))) {
      if (is.null(xlab)) xlab <- cn[1]
      if (is.null(ylab)) ylab <- cn[2]
      if (is.null(zlab)) zlab <- cn[3]
    }
  }
  if (is.function(col)) {
    span <- range(zvals, na.rm = TRUE, finite = TRUE)
    scaled <- (zvals - span[1]) / (if (diff(span) > 0) diff(span) else 1)
    ramp <- grDevices::colorRamp(col(100))(pmin(pmax(c(scaled), 0), 1))
    ramp[is.na(ramp)] <- 0
    col <- matrix(grDevices::rgb(ramp, maxColorValue = 255), n1, n2)
  }
  call <- c(list(xs, ys, zvals, col = col, xlab = xlab, ylab = ylab, zlab = zlab), dots)
  grid_dim <- c(n1, n2)
  normals <- persp_function_columns(normal, "normal", 3L, args, grid_dim)
  if (!is.null(normals)) {
    call[c("normal_x", "normal_y", "normal_z")] <- normals
  }
  texture <- persp_function_columns(texcoords, "texcoords", 2L, args, grid_dim)
  if (!is.null(texture)) {
    call[c("texture_s", "texture_t")] <- texture
  }
  if (parametric) {
    call$xlim <- if (!missing(xlim)) xlim
    call$ylim <- if (!missing(ylim)) ylim
  }
  do.call(persp3d, call)
}

# persp3d.function()'s normals or texture coordinates: `given` (a function of the
# grid's arguments, or a matrix with a row per grid point) as one grid-shaped matrix
# per column, or NULL.
persp_function_columns <- function(given, arg, columns, args, grid_dim) {
  if (is.null(given)) return(NULL)
  values <- if (is.function(given)) do.call(given, args) else given
  points <- prod(grid_dim)
  if (!is.numeric(values) || !is.matrix(values) || ncol(values) != columns ||
      nrow(values) != points) {
    stop_arg(arg, sprintf("must %s a %d x %d numeric matrix (a row for each grid point)",
                          if (is.function(given)) "return" else "be", points, columns))
  }
  lapply(seq_len(columns), function(j) matrix(values[, j], grid_dim[1], grid_dim[2]))
}

# persp3d()'s grid: vectors x, y increasing with a matrix z, or three
# matrices of one shape (parametric).
check_persp_grid <- function(x, y, z) {
  if (!is.numeric(z) || !length(z)) stop_arg("z", "must be a numeric matrix")
  parametric <- is.matrix(x) || is.matrix(y)
  if (parametric) {
    if (!is.matrix(z)) stop_arg("z", "must be a matrix when 'x' or 'y' is one")
    for (arg in list(list(x, "x"), list(y, "y"))) {
      if (!is.numeric(arg[[1]]) || !is.matrix(arg[[1]]) || !identical(dim(arg[[1]]), dim(z))) {
        stop_arg(arg[[2]], sprintf("must be a %d x %d matrix, as 'z'", nrow(z), ncol(z)))
      }
    }
    if (any(dim(z) < 2L)) stop_arg("z", "must have at least 2 rows and 2 columns")
  } else {
    for (arg in list(list(x, "x"), list(y, "y"))) {
      if (!is.numeric(arg[[1]]) || length(arg[[1]]) < 2L) {
        stop_arg(arg[[2]], "must be at least 2 increasing grid values")
      }
      if (any(diff(arg[[1]]) <= 0, na.rm = TRUE)) {
        stop_arg(arg[[2]], "must be increasing ('x' and 'y' values expected in ascending order)")
      }
    }
  }
  list(parametric = parametric)
}
