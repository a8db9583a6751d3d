#' Axes, boxes and text outside the data, the rgl 1.x way
#'
#' rgl 1.x's `axes3d()`, `axis3d()`, `box3d()`, `title3d()` and
#' `mtext3d()`. They draw with the persistent material ([material3d()]) and
#' `...`, under `par3d(ignoreExtent = TRUE)`: what they add does not change
#' the bounding box that later decorations measure.
#'
#' @section Edges:
#' The box around the data has 12 edges, named as in rgl by three
#' characters: the axis the edge runs along (`"x"`, `"y"`, `"z"`), then `-`
#' or `+` for the low or high end of each of the other two axes in order
#' (`"x+-"`: along x at high y and low z). Missing characters are `-`
#' (with `mtext3d(floating = TRUE)`, `+`).
#'
#' `axes3d()` with `edges = "bbox"` (the default) draws the axes with
#' [bbox3d()], the faces as lines (`front` and `back` default to `"lines"`),
#' the full box when `box = TRUE`; `labels`, `tick` and `nticks` do not
#' apply there (as in rgl). With edge names it draws one `axis3d()` per
#' edge. `axis3d()` draws a line along the edge over the ticks, ticks at
#' `at` (by default [pretty()] values of the data's range, `nticks`
#' suggested) pointing away from the box's centre (5% of the distance from
#' the centre to the edge), and labels three tick lengths out. Its edge lies
#' on the data's box widened by 3% about its centre, or through `pos` (the
#' other two coordinates). `box3d()` draws the 12 edges of that widened box.
#'
#' @section Margin text:
#' `mtext3d()` places text in the margin of an edge: `at` along the edge
#' (`NA` or `NULL` the middle, `-Inf` and `Inf` its ends), `line` lines out
#' the way the bbox's ticks point (the ticks run from line 0 to 1, their
#' labels sit at line 2), and `level` lines out in the third direction, one
#' line being one tick length of [bbox3d()] along that axis. With `floating
#' = FALSE` the edge is the named one; with `floating = TRUE` the edge is the
#' one the bbox decoration puts its ticks on for that axis, the signs saying
#' whether the text is on the same side as the ticks (`+`) or the opposite
#' one (`-`). Without a decoration, a tickless invisible one is set up (as
#' rgl does). `floating = NA` is rgl's legacy placement: on the 3%-widened
#' box, `line` lines of three 5% ticks out from the edge (or at `pos`), not
#' tied to the decoration. The text is kept in these margin coordinates
#' (the same as `text3d(at, line, level, margin = edge, floating = )`) and
#' placed for every view: floating text moves with the decoration's ticks
#' when the view turns and the bbox chooses another edge, as in rgl. Margin
#' text needs a [bbox3d()] decoration, and follows the data's box too when
#' more data is added (as rgl's does).
#'
#' `title3d()` draws `main` on edge `"x++"` (line 2, level 2) and `sub` on
#' `"x--"` (line 2), fixed, and the axis labels floating on the edges of
#' the ticks (line 4, level 1); `line`, `level` and `floating` replace those
#' defaults.
#'
#' @param edges `"bbox"`, or edge names (see Edges).
#' @param labels Whether to label the ticks, or (`axis3d()`) the labels.
#' @param tick Whether to draw tick marks.
#' @param nticks Suggested number of ticks.
#' @param box Whether `axes3d("bbox")` draws the full box.
#' @param expand How much `axes3d("bbox")` widens the box (see [bbox3d()]).
#' @param edge One edge name.
#' @param at Tick positions (`axis3d()`, at most 1000, as [rgl.bbox()]'s
#'   `xat`), or where along the edge (`mtext3d()`).
#' @param line,level Margin lines out from the edge, see Margin text.
#' @param pos For `axis3d()` and legacy `mtext3d()`: a point whose other two
#'   coordinates place the edge.
#' @param text,main,sub,xlab,ylab,zlab The text to draw.
#' @param floating `TRUE`, `FALSE` or `NA` (`title3d()`: also `NULL`), see
#'   Margin text.
#' @param ... Material arguments, and for `axes3d("bbox")` arguments of
#'   [bbox3d()].
#' @return The ids of the objects added, invisibly (named by what they are).
#' @seealso [bbox3d()], [decorate3d()], [grid3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' points3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(0, 0, 1, 1), size = 5)
#' axes3d()
#' title3d("main", "sub", "xlab", "ylab", "zlab")
#' axis3d("x++", at = c(-0.5, 0.5), labels = c("a", "b"), color = "blue")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @name axes3d
NULL

#' @rdname axes3d
#' @export
axes3d <- function(edges = "bbox", labels = TRUE, tick = TRUE, nticks = 5, box = FALSE,
                   expand = 1.03, ...) {
  box <- check_flag(box, "box")
  if (!is.character(edges) || !length(edges) || anyNA(edges)) {
    stop_arg("edges", 'must be "bbox" or edge names such as "x", "y+", "z--"')
  }
  ensure_device3d()
  if (identical(edges, "bbox")) {
    args <- list(...)
    given <- names(args)
    if (is.null(given)) given <- rep("", length(args))
    if (!"front" %in% given) args$front <- "lines"
    if (!"back" %in% given) args$back <- "lines"
    return(invisible(do.call(bbox3d, c(list(draw_front = box, expand = expand), args))))
  }
  for (e in edges) parse_edge(e, "edges")
  check_flag(tick, "tick")
  old <- par3d(ignoreExtent = TRUE)
  on.exit(par3d(old), add = TRUE)
  result <- integer()
  for (e in edges) {
    ids <- axis3d(e, labels = labels, tick = tick, nticks = nticks, ...)
    result <- c(result, stats::setNames(ids, paste(e, names(ids), sep = ".")))
  }
  invisible(result)
}

#' @rdname axes3d
#' @export
axis3d <- function(edge, at = NULL, labels = TRUE, tick = TRUE, line = 0, pos = NULL,
                   nticks = 5, ...) {
  margin <- parse_edge(edge, "edge")
  check_flag(tick, "tick")
  nticks <- check_count(nticks, "nticks", min = 1, max = 1000)
  if (!is.null(at) && (!is.numeric(at) || anyNA(at))) stop_arg("at", "must be numbers or NULL")
  # Each tick is a label and a segment: far more than fit on an axis only cost time.
  if (length(at) > max_tick_values) {
    stop_arg("at", sprintf("must have at most %d tick values, not %d", max_tick_values, length(at)))
  }
  if (!is.logical(labels) && !is.atomic(labels)) stop_arg("labels", "must be TRUE, FALSE or labels")
  if (is.logical(labels) && length(labels) != 1L) stop_arg("labels", "must be TRUE, FALSE or labels")
  if (!is.logical(labels)) labels <- check_labels(labels, "labels")
  if (!is.null(pos) && (!is.numeric(pos) || length(pos) != 3L)) {
    stop_arg("pos", "must be a point c(x, y, z) (the edge's coordinate may be NA)")
  }
  ensure_device3d()
  ranges <- data_ranges()
  coord <- margin$coord
  range <- ranges$lim[[coord]]
  if (is.null(at)) {
    at <- pretty(range, nticks)
    at <- at[at >= range[1] & at <= range[2]]
  }
  if (!length(at)) return(invisible(integer()))
  if (is.logical(labels)) {
    labels <- if (isTRUE(labels)) format(at) else NA
  } else {
    labels <- rep_len(as.character(labels), length(at))
  }
  anchor <- edge_point(margin, ranges)
  if (!is.null(pos)) anchor[-coord] <- pos[-coord]
  tick_size <- 0.05 * (anchor - ranges$mid)
  tick_size[coord] <- 0
  points <- matrix(anchor, 3, length(at))
  points[coord, ] <- at
  x <- points[1, c(1, length(at))]
  y <- points[2, c(1, length(at))]
  z <- points[3, c(1, length(at))]
  if (tick) {
    x <- c(x, as.vector(rbind(points[1, ], points[1, ] + tick_size[1])))
    y <- c(y, as.vector(rbind(points[2, ], points[2, ] + tick_size[2])))
    z <- c(z, as.vector(rbind(points[3, ], points[3, ] + tick_size[3])))
  }
  old <- par3d(ignoreExtent = TRUE)
  on.exit(par3d(old), add = TRUE)
  result <- c(ticks = segments3d(x, y, z, ...))
  if (!all(is.na(labels))) {
    result <- c(result, labels = text3d(points[1, ] + 3 * tick_size[1],
                                        points[2, ] + 3 * tick_size[2],
                                        points[3, ] + 3 * tick_size[3], texts = labels, ...))
  }
  invisible(result)
}

#' @rdname axes3d
#' @export
box3d <- function(...) {
  ensure_device3d()
  # Several objects: a failure part way removes those already added.
  all_or_nothing({
    ranges <- data_ranges()
    old <- par3d(ignoreExtent = TRUE)
    on.exit(par3d(old), add = TRUE)
    result <- integer()
    if (ranges$strut) {
      # A flat or empty box is given room, by a segment that does count.
      par3d(ignoreExtent = FALSE)
      result <- c(result, strut = segments3d(rep(ranges$lim[[1]], c(2, 2)),
                                             rep(ranges$lim[[2]], c(2, 2)),
                                             rep(ranges$lim[[3]], c(2, 2))))
      par3d(ignoreExtent = TRUE)
    }
    corners <- as.matrix(expand.grid(x = ranges$wide[[1]], y = ranges$wide[[2]],
                                     z = ranges$wide[[3]]))
    # The 12 edges: corner pairs that differ in one coordinate (corner k - 1
    # has bit j - 1 set when at the high end of axis j).
    ends <- integer()
    for (j in 1:3) {
      for (k in 0:7) {
        if (bitwAnd(k, 2^(j - 1)) == 0) ends <- c(ends, k + 1, k + 2^(j - 1) + 1)
      }
    }
    result <- c(result, lines = segments3d(corners[ends, 1], corners[ends, 2], corners[ends, 3],
                                           ...))
    invisible(result)
  })
}

#' @rdname axes3d
#' @export
mtext3d <- function(text, edge, at = NULL, line = 0, level = 0, floating = FALSE, pos = NA,
                    ...) {
  if (missing(text) || !is.atomic(text) || !length(text)) stop_arg("text", "must hold text")
  text <- check_labels(text, "text")
  check_flag(floating, "floating", na_ok = TRUE)
  margin <- parse_edge(edge, "edge", floating = isTRUE(floating))
  for (arg in list(list(line, "line"), list(level, "level"))) {
    if (!is.numeric(arg[[1]]) || !length(arg[[1]]) || any(!is.finite(arg[[1]]))) {
      stop_arg(arg[[2]], "must be finite numbers")
    }
  }
  if (!is.null(at) && (!(is.numeric(at) || all(is.na(at))) || !length(at))) {
    stop_arg("at", "must be numbers (NA, -Inf and Inf too) or NULL")
  }
  if (!all(is.na(pos)) && (!is.numeric(pos) || length(pos) != 3L)) {
    stop_arg("pos", "must be a point c(x, y, z)")
  }
  if (!is.na(floating) && !missing(pos)) {
    if (missing(floating)) floating <- NA else stop_arg("pos", "is only used with floating = NA")
  }
  ensure_device3d()
  old <- par3d(ignoreExtent = TRUE)
  on.exit(par3d(old), add = TRUE)
  if (!is.na(floating) && !nrow(ids3d("bboxdeco"))) dummy_bbox()
  n <- max(length(text), length(line), length(at))
  text <- rep_len(as.character(text), n)
  line <- rep_len(line, n)
  level <- rep_len(level, n)
  bbox <- vtk_call(rglvtk_scene)$bbox
  if (is.na(floating) || is.null(bbox$tickdir)) {
    margin <- parse_edge(edge, "edge")
    ranges <- data_ranges()
    coord <- margin$coord
    at <- if (is.null(at)) rep(mean(ranges$lim[[coord]]), n) else rep_len(at, n)
    anchor <- if (all(is.na(pos))) edge_point(margin, ranges) else pos
    points <- matrix(anchor, 3, n)
    points[coord, ] <- at
    tick_size <- 0.05 * (points[, 1] - ranges$mid)
    tick_size[coord] <- 0
    return(invisible(text3d(points[1, ] + 3 * tick_size[1] * line,
                            points[2, ] + 3 * tick_size[2] * line,
                            points[3, ] + 3 * tick_size[3] * line, texts = text, ...)))
  }
  if (any(!is.finite(par3d("bbox")))) return(invisible(integer()))
  at <- if (is.null(at)) rep(NA_real_, n) else rep_len(as.double(at), n)
  # Margin coordinates, placed by the renderer for every view (floating
  # text follows the decoration's ticks as the view turns).
  invisible(text3d(at, line, level, texts = text, margin = edge, floating = floating, ...))
}

#' @rdname axes3d
#' @export
title3d <- function(main = NULL, sub = NULL, xlab = NULL, ylab = NULL, zlab = NULL, line = NA,
                    level = NA, floating = NULL, ...) {
  if (length(floating)) {
    check_flag(floating, "floating", na_ok = TRUE)
    titles <- labels <- floating
  } else {
    titles <- FALSE
    labels <- TRUE
  }
  for (arg in list(list(line, "line"), list(level, "level"))) {
    if (length(arg[[1]]) != 1L || !(is.numeric(arg[[1]]) || is.na(arg[[1]]))) {
      stop_arg(arg[[2]], "must be a single number or NA")
    }
  }
  pick <- function(value, default) if (is.na(value)) default else value
  # Checked here, so that an error names the argument, not mtext3d()'s.
  check_title_labels(list(main = main, sub = sub, xlab = xlab, ylab = ylab, zlab = zlab))
  ensure_device3d()
  # Several objects: a failure part way removes those already added.
  all_or_nothing({
    result <- integer()
    if (!is.null(main)) {
      result <- c(result, main = mtext3d(main, "x++", line = pick(line, 2), level = pick(level, 2),
                                         floating = titles, ...))
    }
    if (!is.null(sub)) {
      result <- c(result, sub = mtext3d(sub, "x--", line = pick(line, 2), floating = titles, ...))
    }
    for (axis in c("x", "y", "z")) {
      label <- get(paste0(axis, "lab"))
      if (is.null(label)) next
      ids <- mtext3d(label, axis, line = pick(line, 4), level = pick(level, 1),
                     floating = labels, ...)
      result <- c(result, stats::setNames(ids, rep(paste0(axis, "lab"), length(ids))))
    }
    invisible(result)
  })
}

#' Grid lines on a side of the box, the rgl 1.x way
#'
#' rgl 1.x's `grid3d()`: lines in a plane of constant x, y or z, at the
#' low (`"x"`, `"x-"`) or high (`"x+"`) end of the data's box widened by
#' 3%, at the [pretty()] values (`n` suggested) of the other two
#' coordinates, which match [axis3d()]'s ticks with `nticks = n`. A numeric
#' `at` gives those values; a list `at` with `x`, `y` or `z` gives them per
#' coordinate, and the entry of the side's own coordinate gives the planes
#' (several grids). Several `side`s draw several grids. The lines do not
#' count in the bounding box.
#'
#' @param side Sides, see Description.
#' @param at `NULL`, numbers or a list, see Description.
#' @param col,lwd Colour and width of the lines.
#' @param lty Only 1 (solid), as in rgl.
#' @param n Suggested number of lines per direction.
#' @return The ids of the line shapes (named by the coordinate they vary
#'   across; a matrix for several sides), invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- 1:10
#' z <- outer(x - 5, x - 5)
#' persp3d(x, x, z, col = "red", alpha = 0.7, aspect = c(1, 1, 0.5))
#' grid3d(c("x", "y+", "z"))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
grid3d <- function(side, at = NULL, col = "gray", lwd = 1, lty = 1, n = 5) {
  if (missing(side) || !is.character(side) || !length(side) || anyNA(side)) {
    stop_arg("side", 'must name sides such as "x", "y+", "z-"')
  }
  for (s in side) grid_side(s)
  if (!is.null(at) && !is.numeric(at) && !is.list(at)) stop_arg("at", "must be NULL, numbers or a list")
  check_colors(col, "col")
  if (!identical(as.numeric(lty), 1)) stop_arg("lty", "must be 1: only solid lines are supported")
  n <- check_count(n, "n", min = 1, max = 1000)
  ensure_device3d()
  if (length(side) > 1L) {
    return(invisible(sapply(side, grid3d, at = at, col = col, lwd = lwd, lty = lty, n = n)))
  }
  ranges <- data_ranges()
  parsed <- grid_side(side)
  coord <- parsed$coord
  names3 <- c("x", "y", "z")
  if (is.null(at)) {
    at <- list()
  } else if (is.numeric(at)) {
    at <- list(x = at, y = at, z = at)
    at[[coord]] <- NULL
  }
  old <- par3d(ignoreExtent = TRUE)
  on.exit(par3d(old), add = TRUE)
  lo <- vapply(ranges$wide, `[`, numeric(1), 1)
  hi <- vapply(ranges$wide, `[`, numeric(1), 2)
  planes <- at[[names3[coord]]]
  if (is.null(planes)) {
    planes <- ranges$wide[[coord]][parsed$end]
  } else {
    r <- ranges$lim[[coord]]
    planes <- planes[planes >= r[1] & planes <= r[2]]
  }
  result <- integer()
  for (across in setdiff(1:3, coord)) {
    r <- ranges$lim[[across]]
    values <- at[[names3[across]]]
    if (is.null(values)) values <- pretty(r, n)
    values <- values[values >= r[1] & values <= r[2]]
    if (!length(values) || !length(planes)) next
    k <- length(values) * length(planes)
    from <- matrix(lo, k, 3, byrow = TRUE)
    to <- matrix(hi, k, 3, byrow = TRUE)
    from[, across] <- to[, across] <- rep(values, length(planes))
    from[, coord] <- to[, coord] <- rep(planes, each = length(values))
    result[names3[across]] <- segments3d(as.vector(rbind(from[, 1], to[, 1])),
                                         as.vector(rbind(from[, 2], to[, 2])),
                                         as.vector(rbind(from[, 3], to[, 3])),
                                         lwd = lwd, color = col)
  }
  invisible(result)
}

# --- edges, margins and ranges ------------------------------------------------

# An edge name as rgl parses it: the axis (1 to 3) and the signs (+1, -1) of
# the other two axes' ends, in the positions of those axes (the axis's own
# entry is 0).
parse_edge <- function(edge, name, floating = FALSE) {
  if (!is.character(edge) || length(edge) != 1L || is.na(edge) || !nzchar(edge)) {
    stop_arg(name, 'must be an edge name such as "x", "y+", "z--"')
  }
  chars <- strsplit(edge, "")[[1]]
  coord <- match(toupper(chars[1]), c("X", "Y", "Z"))
  default <- if (floating) "+" else "-"
  signs <- c(chars[-1], default, default)[1:2]
  if (is.na(coord) || length(chars) > 3L || !all(signs %in% c("-", "+"))) {
    stop_arg(name, sprintf('"%s" is not an edge name: an axis x, y or z and up to two of - and +',
                           edge))
  }
  out <- c(0, 0, 0)
  out[-coord] <- ifelse(signs == "+", 1, -1)
  list(coord = coord, signs = out)
}

grid_side <- function(side) {
  chars <- c(strsplit(side, "")[[1]], "-")
  coord <- match(toupper(chars[1]), c("X", "Y", "Z"))
  if (is.na(coord) || !chars[2] %in% c("-", "+") || length(chars) > 3L) {
    stop_arg("side", sprintf('"%s" is not a side: x, y or z, optionally followed by - or +', side))
  }
  list(coord = coord, end = if (chars[2] == "+") 2L else 1L)
}

# The data's box as rgl's decorations measure it (par3d("bbox")): `lim`
# per axis, a flat or empty axis given room (`strut`); `wide` the box
# widened by `expand` about its centre; `mid` the centre.
data_ranges <- function(expand = 1.03) {
  bbox <- par3d("bbox")
  strut <- FALSE
  lim <- lapply(1:3, function(k) {
    r <- bbox[2 * k - 1:0]
    d <- diff(r)
    if (is.finite(d) && d > 0) return(r)
    strut <<- TRUE
    if (!is.finite(d) || d < 0) c(0, 1) else if (r[1] == 0) c(-1, 1) else
      r[1] + 0.4 * abs(r[1]) * c(-1, 1)
  })
  mid <- vapply(lim, mean, numeric(1))
  wide <- lapply(1:3, function(k) (lim[[k]] - mid[k]) * expand + mid[k])
  list(lim = lim, wide = wide, mid = mid, strut = strut)
}

# The point of the widened box on the edge `margin` (its own coordinate at
# the low end; the caller sets it).
edge_point <- function(margin, ranges) {
  vapply(1:3, function(k) {
    if (margin$signs[k] > 0) ranges$wide[[k]][2] else ranges$wide[[k]][1]
  }, numeric(1))
}

# rgl's invisible decoration that margin text floats on: no ticks, no faces.
dummy_bbox <- function() {
  bbox3d(xat = numeric(), yat = numeric(), zat = numeric(), front = "cull", back = "cull")
}
