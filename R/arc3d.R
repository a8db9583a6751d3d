#' Draw arcs
#'
#' `arc3d()` draws the arc of the great circle around `center` from `from`
#' to `to`: the shorter way by default. When `from` and `to` are at
#' different distances from `center`, the radius changes along the arc as a
#' logarithmic spiral (evenly in the log of the radius per angle turned),
#' unless `radius` gives the radii. Several arcs are drawn at once when
#' `from`, `to` or `center` are n x 3 matrices (rows recycled to the
#' longest, with `base`); they are one [lines3d()] shape, broken between the
#' arcs.
#'
#' `base` chooses the way round: `0` the shorter arc, `1` the longer one,
#' `k > 1` the longer one with `k - 1` more whole turns; `-k` the shorter
#' way with `k` whole turns (loops make sense for spirals, whose radius
#' changes). The arc is made of pieces that end at `from`, `to`, and the
#' points opposite them, `-from` and `-to` (relative to `center`); `n`
#' segments make each piece, or without `n`, as many as `circle` segments
#' would make of a whole circle. Opposite `from` and `to` leave the plane of
#' the arc undefined: a warning says so and one is chosen.
#'
#' @param from,to Where the arcs start and end: 3 numbers or an n x 3
#'   matrix.
#' @param center The centres, likewise.
#' @param radius The radii of the arc's points (recycled to them); missing:
#'   the logarithmic spiral from `from`'s distance to `to`'s.
#' @param n The number of segments of each piece; missing: from `circle`.
#' @param circle The number of segments of a whole circle.
#' @param base The way round, see Details.
#' @param plot Whether to draw the arcs or return their points.
#' @param ... Material properties for [lines3d()].
#' @return With `plot = TRUE`, the id of the lines, invisibly; otherwise a
#'   3-column matrix of the points, with a row of `NA` between arcs.
#' @seealso [lines3d()]
#' @examples
#' unit <- function(v) v / sqrt(sum(v^2))
#' from <- t(apply(rbind(c(1, 0, 0), c(0, 1, 0), c(0.5, 0.5, 1)), 1, unit))
#' to <- unit(c(0, 0, 1) + c(-0.5, 0.2, 0))
#' open3d(windowRect = c(0, 0, 256, 256))
#' spheres3d(0, 0, 0, radius = 1, col = "white", alpha = 0.2)
#' arc3d(from, to, c(0, 0, 0), col = "red")
#' arc3d(from, 2 * to, c(0, 0, 0), col = "blue")   # spirals out
#' pts <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), n = 4, plot = FALSE)
#' pts      # a quarter circle in 4 segments
#' close3d()
#' @export
arc3d <- function(from, to, center, radius, n, circle = 50, base = 0, plot = TRUE, ...) {
  from <- arc_points(from, "from")
  to <- arc_points(to, "to")
  center <- arc_points(center, "center")
  if (!missing(radius)) {
    if (!is.numeric(radius) || !length(radius) || any(!is.finite(radius)) || any(radius < 0)) {
      stop_arg("radius", "must be finite numbers >= 0")
    }
  }
  if (!missing(n)) n <- check_count(n, "n", min = 1, max = 1e7)
  circle <- check_number(circle, "circle", min = 1)
  if (!is.numeric(base) || !length(base) || any(!is.finite(base)) || any(base != round(base))) {
    stop_arg("base", "must be whole numbers")
  }
  check_flag(plot, "plot")
  if (plot && length(list(...))) material3d_merged(...)
  m <- max(nrow(from), nrow(to), nrow(center), length(base))
  base <- rep_len(base, m)
  row <- function(a, j) a[(j - 1L) %% nrow(a) + 1L, ]
  arcs <- vector("list", m)
  for (j in seq_len(m)) {
    arcs[[j]] <- one_arc(row(from, j), row(to, j), row(center, j), base[j],
                         if (missing(radius)) NULL else radius,
                         if (missing(n)) NULL else n, circle, j)
  }
  points <- do.call(rbind, lapply(seq_len(m), function(j) {
    if (j < m) rbind(arcs[[j]], NA) else arcs[[j]]
  }))
  if (!plot) return(points)
  lines3d(points, ...)
}

arc_points <- function(x, name) {
  if (!is.numeric(x) || any(!is.finite(x))) stop_arg(name, "must be finite numbers")
  if (is.matrix(x)) {
    if (ncol(x) < 3L || !nrow(x)) stop_arg(name, "must be 3 numbers or a matrix of 3 columns")
    return(x[, 1:3, drop = FALSE])
  }
  if (length(x) != 3L) stop_arg(name, "must be 3 numbers or a matrix of 3 columns")
  matrix(as.double(x), 1, 3)
}

# The points of arc `j`: angles phi turned from `from` towards `to`, in the
# plane of the two, to the end angle `base` asks for.
one_arc <- function(from, to, center, base, radius, n, circle, j) {
  a <- from - center
  b <- to - center
  ra <- sqrt(sum(a^2))
  rb <- sqrt(sum(b^2))
  if (ra == 0 || rb == 0) stop_arg(if (ra == 0) "from" else "to", sprintf("of arc %d is at its centre", j))
  ua <- a / ra
  ub <- b / rb
  cosine <- max(-1, min(1, sum(ua * ub)))
  theta <- acos(cosine)
  if (isTRUE(all.equal(theta, pi))) {
    warning(sprintf("Arc %d points are opposite each other!  Arc is not well defined.", j),
            call. = FALSE)
  }
  perp <- ub - cosine * ua
  if (sqrt(sum(perp^2)) < 1e-12) {
    # from and to in one line through the centre: any perpendicular will do.
    axis <- if (abs(ua[1]) < 0.9) c(1, 0, 0) else c(0, 1, 0)
    perp <- axis - sum(axis * ua) * ua
  }
  perp <- perp / sqrt(sum(perp^2))
  end <- if (base > 0) theta - 2 * pi * base else theta + 2 * pi * abs(base)
  # Pieces end where the path passes from, to and the points opposite.
  marks <- sort(unique(c(0, end, seq(0, end, by = if (end >= 0) pi else -pi),
                         theta + pi * seq(floor((min(0, end) - theta) / pi),
                                          ceiling((max(0, end) - theta) / pi)))))
  marks <- marks[marks >= min(0, end) - 1e-12 & marks <= max(0, end) + 1e-12]
  if (end < 0) marks <- rev(marks)
  phi <- 0
  for (k in seq_along(marks)[-1L]) {
    span <- marks[k] - marks[k - 1L]
    if (abs(span) < 1e-12) next
    steps <- if (is.null(n)) max(1L, ceiling(circle * abs(span) / (2 * pi))) else n
    phi <- c(phi, marks[k - 1L] + span * seq_len(steps) / steps)
  }
  r <- if (!is.null(radius)) {
    rep_len(radius, length(phi))
  } else if (end == 0) {
    rep(ra, length(phi))
  } else {
    exp(log(ra) + (log(rb) - log(ra)) * phi / end)
  }
  dirs <- outer(cos(phi), ua) + outer(sin(phi), perp)
  pts <- dirs * r + matrix(center, length(phi), 3, byrow = TRUE)
  # The spiral ends at `to` itself, not at a rounding of it.
  if (is.null(radius) && length(phi) > 1L) pts[length(phi), ] <- to
  pts
}
