# Selection with the mouse: rgl.select(), select3d(), selectpoints3d(),
# identify3d(). What is picked is decided by projecting the data with the
# subscene's model and projection matrices at selection time, as rgl does
# (not by reading back what VTK drew): hidden and translucent points count,
# a sphere drawn as an imposter counts by its centre, every subscene uses
# its own camera, and a million points take a few tens of milliseconds.

# Seconds a waiting loop may wait for the user; Inf unless the option is set
# (tests set it, so that a missed click cannot hang them).
select_timeout <- function() {
  t <- getOption("rglvtk.select.timeout", Inf)
  if (!is.numeric(t) || length(t) != 1L || is.na(t) || t <= 0) {
    stop("option 'rglvtk.select.timeout' must be a number of seconds > 0", call. = FALSE)
  }
  t
}

check_select_button <- function(button) {
  if (!is.character(button) || !length(button) || anyNA(button)) {
    stop_arg("button", 'must be "left", "middle" or "right"')
  }
  check_choice(button[1], "button", c("left", "middle", "right"))
}

is_offscreen <- function(dev) {
  with_device(dev, function() isTRUE(vtk_call(rglvtk_device_info)$offscreen))
}

# The mode of one button of a subscene as the device holds it ("navigate":
# its own navigation), and back: save and restore keep the navigation of
# rgl.open() devices, which par3d() reports by rgl's names.
raw_mouse_mode <- function(sub, button) vtk_call(rglvtk_mouse_modes, sub, TRUE)[button + 1L]

#' Select a rectangle with the mouse
#'
#' rgl 1.x's `rgl.select()`: sets the mouse mode of `button` to
#' `"selecting"` in the subscene, waits until the user has dragged a
#' rectangle with it in the window, puts the mode back and returns the
#' rectangle as `c(x1, y1, x2, y2)`, the corners where the drag began and
#' ended, as fractions of the subscene's viewport from its bottom left.
#' Pressing Escape in the window gives `NULL`, and so does an offscreen
#' device (which has no mouse; rgl's null device does the same). While it
#' waits, R's event loop keeps every window and callback working.
#'
#' `options(rglvtk.select.timeout = seconds)` bounds the wait (then the
#' result is `NULL`); it is unset (no limit) by default.
#'
#' @param button Which button selects: `"left"`, `"middle"` or `"right"`.
#' @param dev,subscene The device and subscene.
#' @return The rectangle, or `NULL`.
#' @seealso [select3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' points3d(rnorm(100), rnorm(100), rnorm(100))
#' if (interactive()) {
#'   rect <- rgl.select("left")
#' }
#' close3d()
#' @export
rgl.select <- function(button = c("left", "middle", "right"), dev = cur3d(),
                       subscene = currentSubscene3d(dev)) {
  button <- check_select_button(button)
  if (missing(dev)) dev <- ensure_device3d()
  if (dev == 0L) stop_arg("dev", "is 0: no device is open")
  b <- c(left = 1L, right = 2L, middle = 3L)[[button]]
  if (is_offscreen(dev)) return(NULL)
  timeout <- select_timeout()
  with_subscene(dev, subscene, function(sub) {
    old <- raw_mouse_mode(sub, b)
    vtk_call(rglvtk_mouse_set_mode, sub, b, "selecting")
    vtk_call(rglvtk_select_set_state, 1L)
    on.exit(if (dev %in% rglvtk_device_ids()) {
      vtk_call(rglvtk_select_set_state, 1L)
      vtk_call(rglvtk_mouse_set_mode, sub, b, old)
    })
    deadline <- Sys.time() + timeout
    repeat {
      if (!dev %in% rglvtk_device_ids()) return(NULL)  # the window was closed
      s <- vtk_call(rglvtk_select_state)
      if (s$state >= 3L) break
      if (Sys.time() > deadline) return(NULL)
      run_mouse_callbacks()
      Sys.sleep(0.02)
    }
    if (s$state == 3L) s$rect else NULL
  })
}

#' Select a region of the scene with the mouse
#'
#' rgl 1.x's `select3d()`: lets the user drag a rectangle ([rgl.select()])
#' and returns a function `f(x, y, z)` that says which points fall inside it:
#' those whose projection with the subscene's camera *at the time of the
#' selection* lies in the rectangle and between the near and far planes. As
#' in rgl, moving the scene afterwards does not change the selected region.
#' `selectionFunction3d()` makes such a function from a projection
#' ([rgl.projection()]: `model`, `proj`, `view`) and a rectangle `c(x1, y1,
#' x2, y2)` of viewport fractions. `rgl.select3d()` is rgl's deprecated name
#' of `select3d()`.
#'
#' Points are tested by that projection rather than by what VTK drew, as in
#' rgl: hidden and translucent points are selected too, spheres by their
#' centres, and a million points take a few tens of milliseconds.
#'
#' @inheritParams rgl.select
#' @param proj A projection, as [rgl.projection()] returns.
#' @param region The rectangle, by default `proj$region`.
#' @return A function of `x, y, z` (anything [xyz.coords()] takes) that
#'   returns a logical vector, or `NULL` when the selection was given up.
#' @seealso [selectpoints3d()], [identify3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' x <- rnorm(1000); y <- rnorm(1000); z <- rnorm(1000)
#' points3d(x, y, z)
#' # The left half of the view, as if dragged from the top left corner:
#' f <- selectionFunction3d(rgl.projection(), c(0, 1, 0.5, 0))
#' table(f(x, y, z))
#' if (interactive()) {
#'   f <- select3d()
#'   if (!is.null(f)) {
#'     keep <- f(x, y, z)
#'     pop3d()
#'     points3d(x[keep], y[keep], z[keep], color = "red")
#'     points3d(x[!keep], y[!keep], z[!keep])
#'   }
#' }
#' close3d()
#' @export
select3d <- function(button = c("left", "middle", "right"), dev = cur3d(),
                     subscene = currentSubscene3d(dev)) {
  if (missing(dev)) dev <- ensure_device3d()
  rect <- rgl.select(button, dev = dev, subscene = subscene)
  if (is.null(rect)) return(NULL)
  proj <- with_subscene(dev, subscene, function(sub) vtk_call(rglvtk_projection))
  selectionFunction3d(proj, region = rect)
}

#' @rdname select3d
#' @export
rgl.select3d <- function(button = c("left", "middle", "right"), dev = cur3d(),
                         subscene = currentSubscene3d(dev)) {
  .Deprecated("select3d")
  select3d(button, dev = dev, subscene = subscene)
}

#' @rdname select3d
#' @export
selectionFunction3d <- function(proj, region = proj$region) {
  proj <- check_projection(proj, "proj")
  if (!is.numeric(region) || length(region) != 4L || anyNA(region)) {
    stop_arg("region", "must be c(x1, y1, x2, y2)")
  }
  lo <- pmin(region[1:2], region[3:4])
  hi <- pmax(region[1:2], region[3:4])
  m <- proj$proj %*% proj$model
  force(m)
  function(x, y = NULL, z = NULL) {
    xyz <- grDevices::xyz.coords(x, y, z)
    in_window(m, xyz$x, xyz$y, xyz$z, lo, hi)
  }
}

# Which points project into [lo, hi] (window fractions) with depth in [0, 1]
# under the combined matrix m = proj %*% model (in C++: a million points in
# a few milliseconds).
in_window <- function(m, x, y, z, lo, hi) {
  rglvtk_points_in_window(m, as.double(x), as.double(y), as.double(z), as.double(lo),
                          as.double(hi))
}

# Squared distances in window fractions from each point to the rectangle
# [lo, hi] (0 inside it); Inf for points outside the depth range.
window_distance <- function(m, x, y, z, lo, hi) {
  rglvtk_window_distances(m, as.double(x), as.double(y), as.double(z), as.double(lo),
                          as.double(hi))
}

#' Select points of the scene with the mouse
#'
#' rgl 1.x's `selectpoints3d()`: the user drags a rectangle ([select3d()])
#' and gets the vertices of `objects` inside it -- their coordinates
#' (`value = TRUE`, unique rows) or a matrix of `id` and `index` (the row of
#' the vertex in the object's vertices: the kept vertices of points, lines
#' and faces, the centres of spheres and sprites, the anchors of texts).
#' With `closest = TRUE` and no vertex inside the rectangle, the vertices
#' nearest to it (in the window) are returned instead. With `multiple =
#' TRUE` selections repeat until one is given up (Escape); a function
#' `multiple(new)` gets each selection's new rows and returns whether to go
#' on.
#'
#' @param objects Object ids to search (by default all shapes, [ids3d()]).
#' @param value Whether to return coordinates rather than ids and indices.
#' @param closest Whether to fall back to the nearest vertices.
#' @param multiple `FALSE`, `TRUE` or a function, see Description.
#' @param ... Passed to [select3d()] (`button`, `dev`, `subscene`).
#' @return A matrix with columns `x, y, z` or `id, index`.
#' @seealso [select3d()], [identify3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' xyz <- cbind(rnorm(20), rnorm(20), rnorm(20))
#' id <- points3d(xyz)
#' if (interactive()) {
#'   # Click near a point to select it and put a sphere there; Escape ends.
#'   selectpoints3d(id, multiple = function(x) {
#'     spheres3d(x, color = "red", alpha = 0.3, radius = 0.2)
#'     TRUE
#'   })
#' }
#' close3d()
#' @export
selectpoints3d <- function(objects = ids3d()$id, value = TRUE, closest = TRUE, multiple = FALSE,
                           ...) {
  check_flag(value, "value")
  check_flag(closest, "closest")
  if (!is.function(multiple)) check_flag(multiple, "multiple")
  if (!is.numeric(objects) || anyNA(objects)) stop_arg("objects", "must be object ids")
  result <- if (value) cbind(x = numeric(), y = numeric(), z = numeric()) else
    cbind(id = integer(), index = integer())
  verts <- lapply(objects, function(id) {
    tryCatch(vtk_call(rglvtk_shape_vertices, as.integer(id)), error = function(e) NULL)
  })
  repeat {
    f <- select3d(...)
    if (is.null(f)) break
    env <- environment(f)
    found <- select_vertices(objects, verts, env$m, env$lo, env$hi, closest, value)
    result <- rbind(result, found)
    if (value) result <- unique(result)
    if (is.function(multiple)) {
      if (nrow(found) && !isTRUE(multiple(found))) break
    } else if (!multiple) {
      break
    }
  }
  result
}

# The vertices in the rectangle; with none and `closest`, those nearest it.
select_vertices <- function(objects, verts, m, lo, hi, closest, value) {
  hits <- lapply(verts, function(v) {
    if (is.null(v) || !nrow(v)) return(integer())
    which(in_window(m, v[, 1], v[, 2], v[, 3], lo, hi))
  })
  if (!length(unlist(hits)) && closest) {
    d <- lapply(verts, function(v) {
      if (is.null(v) || !nrow(v)) numeric() else window_distance(m, v[, 1], v[, 2], v[, 3], lo, hi)
    })
    best <- suppressWarnings(min(unlist(d)))
    hits <- lapply(d, function(di) if (is.finite(best)) which(di == best) else integer())
  }
  rows <- lapply(seq_along(objects), function(k) {
    i <- hits[[k]]
    if (!length(i)) return(NULL)
    if (value) {
      out <- verts[[k]][i, , drop = FALSE]
      colnames(out) <- c("x", "y", "z")
      out
    } else {
      cbind(id = rep(as.integer(objects[k]), length(i)), index = i)
    }
  })
  out <- do.call(rbind, rows)
  if (is.null(out)) {
    out <- if (value) cbind(x = numeric(), y = numeric(), z = numeric()) else
      cbind(id = integer(), index = integer())
  }
  out
}

#' Identify points with the mouse
#'
#' rgl 1.x's `identify3d()`, like [graphics::identify()]: each click of the
#' first of `buttons` picks the point nearest the pointer (within `tolerance`
#' pixels, in the current subscene's projection) and, with `plot = TRUE`,
#' labels it with [text3d()]; a click of the second button, or `n` points,
#' ends it. A click with no point near it, or on a point already picked,
#' prints a note. Offscreen devices have no mouse: the result is then empty
#' at once. `options(rglvtk.select.timeout = )` bounds the wait (see
#' [rgl.select()]).
#'
#' @param x,y,z The points' coordinates (anything [xyz.coords()] takes).
#' @param labels Labels, recycled.
#' @param n The most points to identify.
#' @param plot Whether to label the picked points.
#' @param adj `adj` of the labels' [text3d()].
#' @param tolerance Pixels from the pointer within which a point is picked.
#' @param buttons One or two of `"left"`, `"right"`, `"middle"`: the first
#'   picks, the second ends.
#' @return The indices of the picked points, in the order picked.
#' @seealso [select3d()], [selectpoints3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' xyz <- cbind(rnorm(10), rnorm(10), rnorm(10))
#' points3d(xyz, size = 5)
#' if (interactive()) {
#'   identify3d(xyz)
#' }
#' close3d()
#' @export
identify3d <- function(x, y = NULL, z = NULL, labels = seq_along(x), n = length(x),
                       plot = TRUE, adj = c(-0.1, 0.5), tolerance = 20,
                       buttons = c("right", "middle")) {
  xyz <- grDevices::xyz.coords(x, y, z)
  force(labels)
  n <- check_count(n, "n", min = 0)
  check_flag(plot, "plot")
  tolerance <- check_number(tolerance, "tolerance", min = 0)
  if (!is.character(buttons) || !length(buttons) || length(buttons) > 2L || anyNA(buttons)) {
    stop_arg("buttons", 'must be one or two of "left", "right", "middle"')
  }
  buttons <- vapply(buttons, check_choice, character(1), name = "buttons",
                    choices = c("left", "right", "middle"))
  labels <- rep_len(as.character(labels), length(xyz$x))
  if (!length(xyz$x) || n == 0L) return(integer())
  dev <- ensure_device3d()
  if (is_offscreen(dev)) return(integer())
  timeout <- select_timeout()
  codes <- unname(c(left = 1L, right = 2L, middle = 3L)[buttons])
  message(if (length(codes) > 1L) {
    sprintf("Use the %s button to select, the %s button to quit", buttons[1], buttons[2])
  } else {
    sprintf("Use the %s button to select", buttons[1])
  })
  sub <- currentSubscene3d()
  selected <- integer()
  done <- FALSE
  pick <- function(mx, my) {
    p <- with_subscene(dev, sub, function(s) {
      list(proj = vtk_call(rglvtk_projection))
    })$proj
    m <- p$proj %*% p$model
    w <- m[4, 1] * xyz$x + m[4, 2] * xyz$y + m[4, 3] * xyz$z + m[4, 4]
    px <- ((m[1, 1] * xyz$x + m[1, 2] * xyz$y + m[1, 3] * xyz$z + m[1, 4]) / w + 1) / 2
    py <- ((m[2, 1] * xyz$x + m[2, 2] * xyz$y + m[2, 3] * xyz$z + m[2, 4]) / w + 1) / 2
    pz <- ((m[3, 1] * xyz$x + m[3, 2] * xyz$y + m[3, 3] * xyz$z + m[3, 4]) / w + 1) / 2
    view <- p$view
    d <- sqrt((mx - px * view[3])^2 + (my - (1 - py) * view[4])^2)
    d[is.na(d) | !(0 <= pz & pz <= 1)] <- Inf
    if (!any(is.finite(d)) || min(d) > tolerance) {
      message("no point within tolerance")
      return()
    }
    i <- which.min(d)
    if (i %in% selected) {
      message("nearest point already identified")
      return()
    }
    selected <<- c(selected, i)
    if (plot) {
      with_subscene(dev, sub, function(s) {
        text3d(xyz$x[i], xyz$y[i], xyz$z[i], texts = labels[i], adj = adj)
      })
    }
  }
  saved <- with_subscene(dev, sub, function(s) {
    lapply(codes, function(b) list(mode = raw_mouse_mode(s, b), fns = get_callbacks(dev, s, b)))
  })
  on.exit(if (dev %in% rglvtk_device_ids()) {
    for (k in seq_along(codes)) set_callbacks(dev, sub, codes[k], saved[[k]]$fns, saved[[k]]$mode)
  })
  set_callbacks(dev, sub, codes[1], list(begin = pick))
  if (length(codes) > 1L) set_callbacks(dev, sub, codes[2], list(begin = function(x, y) done <<- TRUE))
  deadline <- Sys.time() + timeout
  while (!done && length(selected) < n && dev %in% rglvtk_device_ids() && Sys.time() <= deadline) {
    run_mouse_callbacks()
    Sys.sleep(0.02)
  }
  selected
}
