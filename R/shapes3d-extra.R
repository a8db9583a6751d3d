#' Ellipsoids of confidence regions
#'
#' `ellipse3d()` returns the ellipsoid `{x: (x - centre)' cov^-1 (x - centre)
#' <= t^2}` as a [mesh3d()] object: a subdivided cube pushed onto the unit
#' sphere (with normals when `smooth`), transformed by the Cholesky factor of
#' the covariance matrix `x`, scaled by `t` (by default the radius of a
#' `level` confidence region of a trivariate normal) and by `scale`, and moved
#' to `centre`. The `lm` and `glm` methods take the covariance of three of the
#' model's coefficients (`which`) and centre the ellipsoid on their estimates,
#' with `t` from the F distribution (or chi-squared for families without a
#' dispersion), and name the axes after the coefficients (`xlab`, `ylab`,
#' `zlab`, which [plot3d.mesh3d()] uses).
#'
#' @param x A 3 x 3 (or larger, see `which`) covariance matrix, or a model.
#' @param scale Scale factors for the three axes.
#' @param centre The centre.
#' @param level Confidence level.
#' @param t The radius in standard deviations.
#' @param which Which three rows and columns (coefficients) to use.
#' @param subdivide How often the cube is subdivided ([subdivision3d()]).
#' @param smooth Whether to give the mesh normals.
#' @param dispersion For `glm`: the dispersion; by default the model's.
#' @param ... Material properties.
#' @return A `mesh3d` object.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' fit <- lm(mpg ~ wt + qsec, data = mtcars)
#' plot3d(ellipse3d(fit, which = 1:3), col = "green", alpha = 0.5, decorate = FALSE)
#' close3d()
#' @export
ellipse3d <- function(x, ...) UseMethod("ellipse3d")

#' @rdname ellipse3d
#' @export
ellipse3d.default <- function(x, scale = c(1, 1, 1), centre = c(0, 0, 0), level = 0.95,
                              t = sqrt(stats::qchisq(level, 3)), which = 1:3, subdivide = 3,
                              smooth = TRUE, ...) {
  if (!is.numeric(x) || !is.matrix(x) || nrow(x) != ncol(x) || nrow(x) < 3L) {
    stop_arg("x", "must be a square covariance matrix of at least 3 rows")
  }
  which <- check_which(which, nrow(x))
  level <- check_number(level, "level", min = 0, max = 1)
  t <- check_number(t, "t", min = 0)
  subdivide <- check_count(subdivide, "subdivide", min = 0, max = 8)
  check_flag(smooth, "smooth")
  scale <- check_vector3(scale, "scale")
  centre <- check_vector3(centre, "centre")
  cov <- x[which, which]
  root <- tryCatch(chol(cov), error = function(e) {
    stop_arg("x", "must be a positive definite covariance matrix")
  })
  sphere <- subdivision3d(cube3d(...), subdivide)
  len <- sqrt(colSums(sphere$vb[1:3, , drop = FALSE]^2))
  sphere$vb <- rbind(sphere$vb[1:3, , drop = FALSE] / rep(len, each = 3), 1)
  if (smooth) sphere$normals <- sphere$vb
  result <- scale3d(transform3d(sphere, rotationMatrix(matrix = root)), t, t, t)
  result <- scale3d(result, scale[1], scale[2], scale[3])
  translate3d(result, centre[1], centre[2], centre[3])
}

#' @rdname ellipse3d
#' @export
ellipse3d.lm <- function(x, which = 1:3, level = 0.95,
                         t = sqrt(3 * stats::qf(level, 3, x$df.residual)), ...) {
  s <- summary(x)
  model_ellipse(s$sigma^2 * s$cov.unscaled, stats::coef(x), which, t, ...)
}

#' @rdname ellipse3d
#' @export
ellipse3d.glm <- function(x, which = 1:3, level = 0.95, t, dispersion, ...) {
  s <- summary(x)
  estimated <- missing(dispersion) && !x$family$family %in% c("poisson", "binomial")
  if (missing(dispersion)) dispersion <- s$dispersion
  if (missing(t)) {
    t <- if (estimated) sqrt(3 * stats::qf(level, 3, s$df[2])) else sqrt(stats::qchisq(level, 3))
  }
  model_ellipse(dispersion * s$cov.unscaled, stats::coef(x), which, t, ...)
}

model_ellipse <- function(cov, coefs, which, t, ...) {
  which <- check_which(which, length(coefs))
  mesh <- ellipse3d.default(cov[which, which], centre = coefs[which], t = t, ...)
  labels <- names(coefs)[which]
  mesh$xlab <- labels[1]
  mesh$ylab <- labels[2]
  mesh$zlab <- labels[3]
  mesh
}

check_which <- function(which, n) {
  if (!is.numeric(which) || length(which) != 3L || anyNA(which) || any(which < 1 | which > n)) {
    stop_arg("which", sprintf("must be three indices from 1 to %d", n))
  }
  which
}

check_vector3 <- function(v, name) {
  if (!is.numeric(v) || !length(v) %in% c(1L, 3L) || any(!is.finite(v))) {
    stop_arg(name, "must be 3 finite numbers")
  }
  rep_len(as.double(v), 3)
}

#' Tubes along a path
#'
#' `cylinder3d()` returns a tube around the path `center` (n points) as a
#' [mesh3d()] of quads: at each point a cross-section (by default a regular
#' polygon of `sides` corners; or the 2 or 3 column matrix `section`) of
#' radius `radius`, turned by `twist` radians, in the plane of the local
#' frame `e2`, `e3` (normal to the tangent `e1`). Missing frame vectors are
#' derived as in rgl: the tangent from the neighbouring points, `e2` from
#' the tangent's change, `e3` their cross product, made orthonormal, and by
#' default (`rotationMinimizing`) carried along the path without twisting
#' (the double reflection method). `closed = 0` leaves the ends open,
#' `-1` caps the start, `-2` both ends; `closed > 0` joins the tube into a
#' ring, the last `closed` points repeating the first ones.
#'
#' @param center The path: anything [grDevices::xyz.coords()] takes.
#' @param radius,twist Radius and twist at each point (recycled).
#' @param e1,e2,e3 Frame vectors at each point, or `NULL` to derive them.
#' @param sides Corners of the default cross-section.
#' @param section A matrix of the cross-section's points (2 or 3 columns).
#' @param closed See Description.
#' @param rotationMinimizing Carry the frame along the path without
#'   twisting.
#' @param debug Draw each point's frame (red e3, green e2, blue e1) and
#'   number.
#' @param keepVars Keep the computation's variables in attribute `"vars"`.
#' @param ... Material properties of the mesh.
#' @return A `mesh3d` object.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' theta <- seq(0, 4 * pi, length.out = 50)
#' knot <- cylinder3d(cbind(cos(theta), sin(theta), theta / 6), radius = 0.2,
#'                    closed = -2)
#' shade3d(addNormals(knot), col = "green")
#' close3d()
#' @export
cylinder3d <- function(center, radius = 1, twist = 0, e1 = NULL, e2 = NULL, e3 = NULL,
                       sides = 8, section = NULL, closed = 0,
                       rotationMinimizing = is.null(e2) && is.null(e3), debug = FALSE,
                       keepVars = FALSE, ...) {
  force(rotationMinimizing)
  xyz <- check_xyz(center, NULL, NULL, names = rep("center", 3))
  center <- cbind(xyz$x, xyz$y, xyz$z)
  n <- nrow(center)
  if (n < 2L) stop_arg("center", "must hold at least 2 points")
  if (any(!is.finite(center))) stop_arg("center", "must be finite")
  if (is.logical(closed) && length(closed) == 1L && !is.na(closed)) closed <- as.numeric(closed)
  closed <- check_count(closed, "closed", min = -2, max = n - 2)
  check_flag(rotationMinimizing, "rotationMinimizing")
  check_flag(debug, "debug")
  check_flag(keepVars, "keepVars")
  if (!is.numeric(radius) || !length(radius) || any(!is.finite(radius))) {
    stop_arg("radius", "must be finite numbers")
  }
  if (!is.numeric(twist) || !length(twist) || any(!is.finite(twist))) {
    stop_arg("twist", "must be finite numbers")
  }
  if (is.null(section)) {
    sides <- check_count(sides, "sides", min = 3)
    theta <- seq(0, 2 * pi, length.out = sides + 1)[-1]
    section <- cbind(cos(theta), sin(theta), 0)
  } else {
    if (!is.numeric(section) || !is.matrix(section) || !ncol(section) %in% 2:3 ||
        nrow(section) < 2L) {
      stop_arg("section", "must be a matrix of 2 or 3 columns and at least 2 points")
    }
    if (ncol(section) == 2L) section <- cbind(section, 0)
    sides <- nrow(section)
  }
  # About 220 B a vertex measured (1e6 vertices).
  check_mesh_memory(as.double(n) * sides, 300,
                    "vertices of cylinder3d() ('center' x 'sides')")
  rows_of <- function(v, name) {
    if (is.null(v)) return(NULL)
    p <- check_xyz(v, NULL, NULL, names = rep(name, 3))
    m <- cbind(p$x, p$y, p$z)
    m[rep_len(seq_len(nrow(m)), n), , drop = FALSE]
  }
  given <- c(e1 = !is.null(e1), e2 = !is.null(e2), e3 = !is.null(e3))
  e1 <- rows_of(e1, "e1")
  e2 <- rows_of(e2, "e2")
  e3 <- rows_of(e3, "e3")
  # Neighbours for the derivatives: wrapping round a closed path, clamped at
  # the ends of an open one.
  inds <- seq_len(n)
  if (closed > 0) {
    before <- c(n - 1 - closed, n - closed, inds)
    after <- c(inds, 1 + closed, 2 + closed)
  } else {
    before <- c(1, 1, inds)
    after <- c(inds, n, n)
  }
  difference <- function(m) (m[after, , drop = FALSE] - m[before, , drop = FALSE])[inds, , drop = FALSE]
  fill_zeros <- function(m, axis) {
    zero <- rowSums(m^2) == 0
    if (all(zero)) {
      m[, axis] <- 1
    } else if (any(zero)) {
      m[1, ] <- m[which(!zero)[1], ]
      for (i in which(zero)[which(zero) > 1]) m[i, ] <- m[i - 1, ]
    }
    m
  }
  if (is.null(e1)) e1 <- difference(center)
  e1 <- fill_zeros(e1, 1)
  if (is.null(e2)) e2 <- difference(e1)
  e2 <- fill_zeros(e2, 2)
  parallel <- rowSums(cross_rows(e1, e2)^2) == 0
  if (any(parallel)) {
    e2[parallel, ] <- cbind(-e2[parallel, 2], e2[parallel, 1], e2[parallel, 3])
    parallel <- rowSums(cross_rows(e1, e2)^2) == 0
    e2[parallel, 1] <- 1
    e2[parallel, 3] <- 0
  }
  if (is.null(e3)) e3 <- cross_rows(e1, e2)
  # Orthonormal frames, the given vectors first.
  first <- order(!given)
  for (i in inds) {
    frame <- orthonormal(rbind(e1[i, ], e2[i, ], e3[i, ]), first)
    e1[i, ] <- frame[1, ]
    e2[i, ] <- frame[2, ]
    e3[i, ] <- frame[3, ]
  }
  if (rotationMinimizing) {
    for (i in seq_len(n - 1)) {
      v1 <- center[i + 1, ] - center[i, ]
      c1 <- sum(v1^2)
      if (c1 == 0) {
        e2[i + 1, ] <- e2[i, ]
      } else {
        r_l <- e2[i, ] - (2 / c1) * sum(v1 * e2[i, ]) * v1
        t_l <- e1[i, ] - (2 / c1) * sum(v1 * e1[i, ]) * v1
        v2 <- e1[i + 1, ] - t_l
        c2 <- sum(v2^2)
        e2[i + 1, ] <- if (c2 == 0) r_l else r_l - (2 / c2) * sum(v2 * r_l) * v2
      }
      e3[i + 1, ] <- cross_rows(e1[i + 1, , drop = FALSE], e2[i + 1, , drop = FALSE])
    }
  }
  radius <- rep_len(as.double(radius), n)
  twist <- rep_len(as.double(twist), n)
  if (debug) {
    for (i in inds) {
      tips <- lapply(list(e3, e2, e1), function(e) center[i, ] + e[i, ] * radius[i] * 1.5)
      segments3d(rbind(center[i, ], tips[[1]], center[i, ], tips[[2]], center[i, ], tips[[3]]),
                 col = rep(c("red", "green", "blue"), each = 2))
    }
    text3d(center, texts = inds)
  }
  rings <- n
  if (closed > 0) {
    rings <- n - closed + 1
    # Spread the frame's turn over the ring, so that its two ends meet.
    if (isTRUE(all.equal(e1[1, ], e1[rings, ]))) {
      angle <- atan2(sum(cross_rows(e2[1, , drop = FALSE], e2[rings, , drop = FALSE]) * e1[1, ]),
                     sum(e2[1, ] * e2[rings, ]))
      twist <- twist + (twist[rings] - twist[1] - angle) * (seq_len(n) - 1) / (rings - 1)
    }
  }
  vertices <- matrix(0, 3, sides * rings)
  for (i in seq_len(rings)) {
    frame <- rbind(e3[i, ], e2[i, ], e1[i, ])
    p <- radius[i] * rotate3d(section, twist[i], 0, 0, 1) %*% frame
    vertices[, (i - 1) * sides + seq_len(sides)] <- t(p) + center[i, ]
  }
  j <- seq_len(sides)
  ring_quads <- rbind(j %% sides + 1, j %% sides + 1 + sides, (j + 1) %% sides + 1 + sides,
                      (j + 1) %% sides + 1)
  quads <- matrix(ring_quads, 4, sides * (rings - 1)) +
    rep(rep((seq_len(rings - 1) - 1) * sides, each = sides), each = 4)
  triangles <- NULL
  if (closed < 0) {
    vertices <- cbind(vertices, center[1, ])
    triangles <- rbind(ncol(vertices), j, c(2:sides, 1))
  }
  if (closed < -1) {
    vertices <- cbind(vertices, center[rings, ])
    triangles <- cbind(triangles, rbind(ncol(vertices), c(2:sides, 1) + (rings - 1) * sides,
                                        j + (rings - 1) * sides))
  }
  if (closed > 0) {
    # The last ring is the first again: its quads use the first ring's vertices.
    last <- (rings - 1) * sides + j
    for (k in j) {
      same <- last[vapply(last, function(v) isTRUE(all.equal(vertices[, v], vertices[, k])),
                          logical(1))]
      quads[quads %in% same] <- k
    }
  }
  result <- qmesh3d(vertices, quads, homogeneous = FALSE)
  if (!is.null(triangles)) result$it <- unname(triangles)
  if (keepVars) attr(result, "vars") <- environment()
  result$material <- fix_material_names(list(...))
  result
}

cross_rows <- function(a, b) {
  cbind(a[, 2] * b[, 3] - a[, 3] * b[, 2], a[, 3] * b[, 1] - a[, 1] * b[, 3],
        a[, 1] * b[, 2] - a[, 2] * b[, 1])
}

# Gram-Schmidt on the rows of the 3 x 3 `frame`, in the order `first`; a
# vector that vanishes is replaced by the cross product of the others.
orthonormal <- function(frame, first) {
  a <- frame[first, , drop = FALSE]
  unit <- function(v) v / sqrt(sum(v^2))
  zero <- function(v) isTRUE(all.equal(as.numeric(v), c(0, 0, 0)))
  cr <- function(u, v) cross_rows(matrix(u, 1), matrix(v, 1))[1, ]
  v1 <- a[1, ]
  if (zero(v1)) v1 <- cr(a[2, ], a[3, ])
  v1 <- unit(v1)
  v2 <- a[2, ] - sum(a[2, ] * v1) * v1
  if (zero(v2)) v2 <- cr(a[3, ], v1)
  v2 <- unit(v2)
  v3 <- a[3, ] - sum(a[3, ] * v1) * v1 - sum(a[3, ] * v2) * v2
  if (zero(v3)) v3 <- cr(v1, v2)
  v3 <- unit(v3)
  rbind(v1, v2, v3)[order(first), , drop = FALSE]
}

#' Triangulate polygons, and draw them filled
#'
#' `triangulate()` splits a polygon in the plane into triangles by ear
#' clipping; several polygons (outlines, and holes inside them) are
#' separated by `NA`. Points given in 3D are triangulated in the plane of
#' two of their coordinates: x and y, or z instead of one that is constant.
#' `polygon3d()` draws the polygon filled (a [mesh3d()] of those triangles,
#' drawn by [shade3d()]) or its outline (`fill = FALSE`, by [lines3d()]);
#' `coords` chooses the two coordinates to triangulate in.
#'
#' @param x,y,z Coordinates, as [grDevices::xyz.coords()] takes them.
#' @param random Accepted for rgl's sake: rglvtk's ear clipping is
#'   deterministic, so `TRUE` and `FALSE` give the same triangles.
#' @param plot `triangulate()`: draw the triangles in 2D (base graphics);
#'   `polygon3d()`: draw (else return the mesh or the outline).
#' @param partial With `NA` (default) or `TRUE`, a polygon that cannot be
#'   triangulated completely returns the triangles found, with a warning or
#'   silently; with `FALSE` it is an error.
#' @param fill Fill the polygon, or draw its outline.
#' @param coords Two of 1, 2, 3: the coordinates to triangulate in.
#' @param ... Material properties.
#' @return `triangulate()`: a 3-row matrix of vertex numbers, counter-
#'   clockwise, with attribute `"nextvert"` (each vertex's successor along
#'   its outline, outlines counter-clockwise and holes clockwise; `NA` at
#'   the `NA`s). `polygon3d()`: the ids drawn, invisibly; with `plot =
#'   FALSE` the mesh (or the outline's points).
#' @examples
#' theta <- seq(0, 2 * pi, length.out = 11)[-11]
#' r <- rep(c(2, 1), 5)
#' triangulate(r * cos(theta), r * sin(theta))
#' open3d(windowRect = c(0, 0, 256, 256))
#' polygon3d(r * cos(theta), r * sin(theta), 0, col = "gold")
#' close3d()
#' @export
triangulate <- function(x, y = NULL, z = NULL, random = TRUE, plot = FALSE, partial = NA) {
  check_flag(random, "random")
  check_flag(plot, "plot")
  check_flag(partial, "partial", na_ok = TRUE)
  xyz <- grDevices::xyz.coords(x, y, z)
  if (identical(xyz$xlab, "Index") && is.null(z) && (is.null(ncol(x)) || ncol(x) == 2L)) {
    px <- xyz$y
    py <- xyz$z
  } else {
    px <- xyz$x
    py <- xyz$y
    if (!diff(range(px, na.rm = TRUE))) px <- xyz$z
    else if (!diff(range(py, na.rm = TRUE))) py <- xyz$z
  }
  px <- as.double(px)
  py <- as.double(py)
  loops <- polygon_loops(px, py)
  if (!length(loops)) stop_arg("x", "must hold a polygon of at least 3 points")
  nextvert <- rep(NA_integer_, length(px))
  area <- vapply(loops, function(l) signed_area(px[l], py[l]), numeric(1))
  # A loop's depth: how many others contain it. Even: an outline; odd: a hole.
  inside <- function(a, b) point_in_polygon(px[loops[[a]][1]], py[loops[[a]][1]], px[loops[[b]]], py[loops[[b]]])
  depth <- vapply(seq_along(loops), function(a) {
    sum(vapply(seq_along(loops), function(b) b != a && inside(a, b), logical(1)))
  }, numeric(1))
  for (k in seq_along(loops)) {
    ccw <- depth[k] %% 2 == 0
    if ((area[k] > 0) != ccw) loops[[k]] <- rev(loops[[k]])
    l <- loops[[k]]
    nextvert[l] <- c(l[-1], l[1])
  }
  triangles <- matrix(integer(), 3, 0)
  for (k in which(depth %% 2 == 0)) {
    holes <- which(depth == depth[k] + 1 &
                     vapply(seq_along(loops), function(h) h != k && inside(h, k), logical(1)))
    ring <- loops[[k]]
    # Holes with the rightmost points first, each bridged to a vertex of the
    # outline that it sees.
    holes <- holes[order(-vapply(holes, function(h) max(px[loops[[h]]]), numeric(1)))]
    for (h in holes) ring <- bridge_hole(ring, loops[[h]], px, py, loops)
    tri <- ear_clip(ring, px, py)
    if (!is.null(attr(tri, "incomplete"))) {
      if (isFALSE(partial)) stop("Cannot triangulate polygon", call. = FALSE)
      if (is.na(partial)) warning("Triangulation is incomplete", call. = FALSE)
    }
    triangles <- cbind(triangles, tri)
  }
  attr(triangles, "incomplete") <- NULL
  if (plot) {
    graphics::plot(px, py, type = "n", xlab = "x", ylab = "y", asp = 1)
    for (t in seq_len(ncol(triangles))) graphics::polygon(px[triangles[, t]], py[triangles[, t]], col = "grey90")
  }
  attr(triangles, "nextvert") <- nextvert
  triangles
}

# The outlines separated by NA, as vertex numbers; a closing point that
# repeats the first is left out, as are loops of fewer than 3 points.
polygon_loops <- function(px, py) {
  ok <- !(is.na(px) | is.na(py))
  run <- cumsum(!ok)
  loops <- split(which(ok), run[ok])
  loops <- lapply(loops, function(l) {
    if (length(l) > 3L && px[l[1]] == px[l[length(l)]] && py[l[1]] == py[l[length(l)]]) l[-length(l)] else l
  })
  unname(Filter(function(l) length(l) >= 3L, loops))
}

signed_area <- function(x, y) {
  n <- length(x)
  j <- c(2:n, 1L)
  sum(x * y[j] - x[j] * y) / 2
}

point_in_polygon <- function(x0, y0, x, y) {
  n <- length(x)
  j <- c(n, seq_len(n - 1L))
  crosses <- ((y > y0) != (y[j] > y0)) & (x0 < (x[j] - x) * (y0 - y) / (y[j] - y) + x)
  sum(crosses, na.rm = TRUE) %% 2 == 1
}

# Whether the open segments p1-p2 and q1-q2 cross.
segments_cross <- function(p1, p2, q1, q2) {
  orient <- function(a, b, c) sign((b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]))
  d1 <- orient(q1, q2, p1)
  d2 <- orient(q1, q2, p2)
  d3 <- orient(p1, p2, q1)
  d4 <- orient(p1, p2, q2)
  d1 * d2 < 0 && d3 * d4 < 0
}

# The outline `ring` with `hole` joined in through a pair of vertices whose
# segment crosses no edge of any loop: ring ... a, hole from b round to b, a ...
bridge_hole <- function(ring, hole, px, py, loops) {
  edges <- do.call(rbind, lapply(loops, function(l) cbind(l, c(l[-1], l[1]))))
  edges <- rbind(edges, cbind(ring, c(ring[-1], ring[1])))
  b_order <- hole[order(-px[hole])]
  for (b in b_order) {
    d <- (px[ring] - px[b])^2 + (py[ring] - py[b])^2
    for (ai in order(d)) {
      a <- ring[ai]
      pa <- c(px[a], py[a])
      pb <- c(px[b], py[b])
      clear <- TRUE
      for (e in seq_len(nrow(edges))) {
        u <- edges[e, 1]
        v <- edges[e, 2]
        if (u %in% c(a, b) || v %in% c(a, b)) next
        if (segments_cross(pa, pb, c(px[u], py[u]), c(px[v], py[v]))) {
          clear <- FALSE
          break
        }
      }
      if (clear) {
        bi <- match(b, hole)
        around <- c(hole[bi:length(hole)], hole[seq_len(bi)])
        return(c(ring[seq_len(ai)], around, ring[ai:length(ring)]))
      }
    }
  }
  stop("Cannot simplify polygon: no hole can be joined to its outline", call. = FALSE)
}

# Ear clipping of the counter-clockwise polygon `ring` (vertex numbers,
# which may repeat where holes are bridged in).
ear_clip <- function(ring, px, py) {
  out <- integer()
  cross2 <- function(a, b, c) (px[b] - px[a]) * (py[c] - py[b]) - (py[b] - py[a]) * (px[c] - px[b])
  in_triangle <- function(p, a, b, c) {
    s1 <- cross2(a, b, p)
    s2 <- cross2(b, c, p)
    s3 <- cross2(c, a, p)
    s1 >= 0 && s2 >= 0 && s3 >= 0
  }
  same_place <- function(p, q) px[p] == px[q] && py[p] == py[q]
  incomplete <- FALSE
  while (length(ring) > 3L) {
    n <- length(ring)
    found <- FALSE
    for (i in seq_len(n)) {
      a <- ring[(i - 2L) %% n + 1L]
      b <- ring[i]
      c <- ring[i %% n + 1L]
      if (cross2(a, b, c) <= 0) next
      ear <- TRUE
      for (p in ring) {
        if (p == a || p == b || p == c || same_place(p, a) || same_place(p, b) ||
            same_place(p, c)) next
        if (in_triangle(p, a, b, c)) {
          ear <- FALSE
          break
        }
      }
      if (ear) {
        out <- c(out, a, b, c)
        ring <- ring[-i]
        found <- TRUE
        break
      }
    }
    if (!found) {
      incomplete <- TRUE
      break
    }
  }
  if (length(ring) == 3L && cross2(ring[1], ring[2], ring[3]) > 0) out <- c(out, ring)
  res <- matrix(out, nrow = 3)
  if (incomplete) attr(res, "incomplete") <- TRUE
  res
}

#' @rdname triangulate
#' @export
polygon3d <- function(x, y = NULL, z = NULL, fill = TRUE, plot = TRUE, coords, random = TRUE,
                      ...) {
  check_flag(fill, "fill")
  check_flag(plot, "plot")
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  if (!fill) {
    n <- length(xyz$x)
    breaks <- c(which(is.na(xyz$x) | is.na(xyz$y) | is.na(xyz$z)), n + 1L)
    start <- 1L
    loop <- integer()
    for (k in seq_along(breaks)) {
      if (breaks[k] > start) loop <- c(loop, if (length(loop)) NA, start:(breaks[k] - 1L), start)
      start <- breaks[k] + 1L
    }
    pts <- cbind(xyz$x[loop], xyz$y[loop], xyz$z[loop])
    if (plot) return(invisible(lines3d(pts, ...)))
    return(pts)
  }
  if (missing(coords)) {
    tri <- triangulate(xyz, random = random)
  } else {
    if (!is.numeric(coords) || length(coords) < 2L || any(!coords[1:2] %in% 1:3) ||
        coords[1] == coords[2]) {
      stop_arg("coords", "must be two different coordinates among 1, 2, 3")
    }
    tri <- triangulate(xyz[[c("x", "y", "z")[coords[1]]]], xyz[[c("x", "y", "z")[coords[2]]]],
                       random = random)
  }
  attr(tri, "nextvert") <- NULL
  shape <- tmesh3d(rbind(xyz$x, xyz$y, xyz$z, 1), indices = tri)
  if (plot) shade3d(shape, ...) else shape
}

#' Solids from outlines: extrusions and solids of revolution
#'
#' `extrude3d()` turns the polygon `x, y` (holes separated by `NA`, as
#' [triangulate()] takes them) into a slab `thickness` deep, from z = 0 to z =
#' `thickness`; `turn3d()` turns the curve `x, y` (y >= 0) round the x axis
#' in `n` steps. Both return a [mesh3d()]; `smooth` gives normals (the sides
#' of an extrusion, and the surface of revolution, shade smoothly).
#'
#' @param x,y The outline, as [grDevices::xy.coords()] takes it.
#' @param thickness The depth of the extrusion.
#' @param n Steps round the axis.
#' @param smooth Whether to add normals.
#' @param ... Material properties.
#' @return A `mesh3d` object.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(extrude3d(c(0, 2, 2, 1, 1, 0), c(0, 0, 1, 1, 2, 2), thickness = 0.5),
#'         col = "orange")
#' shade3d(translate3d(turn3d(c(0, 1, 1.5, 2), c(0, 0.5, 0.5, 0), n = 24, smooth = TRUE),
#'                     3, 0, 0), col = "steelblue")
#' close3d()
#' @export
extrude3d <- function(x, y = NULL, thickness = 1, smooth = FALSE, ...) {
  thickness <- check_number(thickness, "thickness")
  check_flag(smooth, "smooth")
  xy <- grDevices::xy.coords(x, y)
  x <- xy$x
  y <- xy$y
  it <- triangulate(x, y, partial = FALSE)
  nextvert <- attr(it, "nextvert")
  attr(it, "nextvert") <- NULL
  n <- length(x)
  top <- it
  bottom <- it[c(1, 3, 2), , drop = FALSE] + n
  mesh <- tmesh3d(rbind(c(x, x), c(y, y), c(rep(thickness, n), rep(0, n)), 1),
                  cbind(top, bottom), material = list(...))
  from <- seq_len(n)
  keep <- !is.na(nextvert)
  mesh$ib <- rbind(from + n, nextvert + n, nextvert, from)[, keep, drop = FALSE]
  if (smooth) {
    # The walls get vertices of their own, with normals facing out.
    mesh$ib <- mesh$ib + ncol(mesh$vb)
    mesh$vb <- cbind(mesh$vb, mesh$vb)
    normals <- rbind(0, 0, c(rep(1, n), rep(-1, n)))
    normals <- cbind(normals, normals)
    after <- nextvert[nextvert]
    dx <- x[after] - x[from]
    dy <- y[after] - y[from]
    len <- sqrt(dx^2 + dy^2)
    wall <- c(nextvert + 2 * n, nextvert + 3 * n)
    ok <- !is.na(wall)
    normals[, wall[ok]] <- rbind(rep(dy / len, 2), -rep(dx / len, 2), 0)[, ok, drop = FALSE]
    mesh$normals <- normals
  }
  mesh
}

#' @rdname extrude3d
#' @export
turn3d <- function(x, y = NULL, n = 12, smooth = FALSE, ...) {
  n <- check_count(n, "n", min = 3)
  check_flag(smooth, "smooth")
  xy <- grDevices::xy.coords(x, y)
  x <- xy$x
  y <- zapsmall(xy$y)
  if (anyNA(x) || anyNA(y) || any(y < 0)) stop_arg("y", "must be finite and >= 0")
  len <- length(x)
  # About 110 B a vertex measured (1e6 vertices).
  check_mesh_memory(as.double(len) * n, 160, "vertices of turn3d() ('x' x 'n')")
  theta <- seq(0, 2 * pi, length.out = n + 1)[-(n + 1)]
  vb <- do.call(cbind, lapply(seq_len(len), function(i) {
    rbind(x[i], sin(theta) * y[i], cos(theta) * y[i], 1)
  }))
  if (smooth) {
    nx <- -diff(y)
    nx <- c(nx, 0) + c(0, nx)
    ny <- diff(x)
    ny <- c(ny, 0) + c(0, ny)
    nlen <- sqrt(nx^2 + ny^2)
    nlen[nlen == 0] <- 1
    nx <- nx / nlen
    ny <- ny / nlen
    normals <- do.call(cbind, lapply(seq_len(len), function(i) {
      rbind(nx[i], sin(theta) * ny[i], cos(theta) * ny[i], 1)
    }))
  }
  zero <- y == 0
  it <- matrix(numeric(), 3, 0)
  ib <- matrix(numeric(), 4, 0)
  for (i in seq_len(len)[-1]) {
    # The rings of points i - 1 and i, each in reverse, and one step on.
    curr <- i * n - 0:(n - 1)
    prev <- curr - n
    step <- function(v) c(v[1] + 1 - n, v[-1] + 1)
    if (zero[i] && zero[i - 1]) next
    if (zero[i - 1]) it <- cbind(it, rbind(prev, curr, step(curr)))
    else if (zero[i]) it <- cbind(it, rbind(prev, curr, step(prev)))
    else ib <- cbind(ib, rbind(prev, curr, step(curr), step(prev)))
  }
  mesh <- tmesh3d(vb, it, normals = if (smooth) t(normals), material = list(...))
  if (length(ib)) mesh$ib <- ib
  mesh
}
