#' Arrows
#'
#' `arrow3d()` draws an arrow from `p0` to its head at `p1`, laid out in the
#' plane of the screen as the scene is seen now (in window coordinates, with
#' the perspective turned off while it is built, as rgl does), so that its
#' barbs open towards the viewer's sides. `"extrusion"` (the default) is a
#' flat arrow with a thickness, drawn by [shade3d()]; `"flat"` the same
#' outline filled, by [polygon3d()]; `"rotation"` the outline turned round
#' the shaft into a solid, by [shade3d()]; `"lines"` a shaft and `n` barbs,
#' by [segments3d()]. The barbs are `barblen` long (by default `s` times the
#' arrow's length, in window units) and open at `theta`; the shaft is
#' `width` times the barbs' span wide, and the extrusion `thickness` times
#' that span thick.
#'
#' @param p0,p1 The base and the head of the arrow.
#' @param barblen The barbs' length, in window units; by default from `s`.
#' @param s The barbs' length as a fraction of the arrow's.
#' @param theta The angle between shaft and barbs, in radians.
#' @param type `"extrusion"`, `"lines"`, `"flat"` or `"rotation"`.
#' @param n The number of barbs (`"lines"`) or of steps round the shaft
#'   (`"rotation"`).
#' @param width The shaft's width as a fraction of the barbs' span.
#' @param thickness The extrusion's thickness as a fraction of the barbs'
#'   span.
#' @param spriteOrigin `NULL`, or points (anything [xyz.coords()] takes):
#'   the arrow, with `p0` and `p1` relative to them, is drawn as 3D sprites
#'   at every one ([sprites3d()] with `shapes`), keeping its orientation on
#'   the screen as the scene turns: a way to point at places in the scene.
#' @param plot Draw the arrow (else return its mesh, or its points for
#'   `"lines"` and `"flat"`).
#' @param ... Material properties.
#' @return The ids drawn, invisibly; with `plot = FALSE` the mesh or the
#'   points.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' points3d(c(0, 1), c(0, 1), c(0, 1))
#' arrow3d(c(0, 0, 0), c(1, 1, 1), col = "red")
#' arrow3d(c(1, 0, 0), c(0, 1, 1), type = "lines", col = "blue")
#' # Arrows pointing at two places, keeping their look as the scene turns:
#' arrow3d(c(0.2, 0.2, 0.2), c(0, 0, 0), spriteOrigin = rbind(c(1, 0, 0), c(0, 1, 0)),
#'         type = "rotation", col = "purple")
#' close3d()
#' @export
arrow3d <- function(p0 = c(1, 1, 1), p1 = c(0, 0, 0), barblen, s = 1 / 3, theta = pi / 12,
                    type = c("extrusion", "lines", "flat", "rotation"), n = 3, width = 1 / 3,
                    thickness = 0.618 * width, spriteOrigin = NULL, plot = TRUE, ...) {
  type <- if (identical(type, c("extrusion", "lines", "flat", "rotation"))) "extrusion" else
    check_choice(type, "type", c("extrusion", "lines", "flat", "rotation"))
  p0 <- check_point(p0, "p0")
  p1 <- check_point(p1, "p1")
  if (all(p0 == p1)) stop_arg("p1", "must differ from 'p0'")
  s <- check_number(s, "s")
  theta <- check_number(theta, "theta")
  n <- check_count(n, "n", min = if (type == "rotation") 3 else 1)
  width <- check_number(width, "width", min = 0)
  thickness <- check_number(thickness, "thickness", min = 0)
  check_flag(plot, "plot")
  if (!is.null(spriteOrigin)) {
    spriteOrigin <- check_xyz(spriteOrigin, NULL, NULL, names = rep("spriteOrigin", 3))
  }
  # The ids drawn, or (with spriteOrigin) the sprites holding them.
  drawn <- function(id) {
    if (is.null(spriteOrigin)) return(invisible(id))
    invisible(sprites3d(spriteOrigin$x, spriteOrigin$y, spriteOrigin$z, shapes = id))
  }
  if (plot) material3d_call(...)  # checked before anything is drawn
  ensure_device3d()
  old <- par3d(FOV = 0)
  on.exit(par3d(old))
  projection <- rgl.projection()
  w <- rgl.user2window(rbind(p0, p1), projection = projection)
  w0 <- w[1, ]
  w1 <- w[2, ]
  along <- w1 - w0
  len <- sqrt(sum(along^2))
  if (missing(barblen)) barblen <- s * len else {
    barblen <- check_number(barblen, "barblen", min = 0)
    s <- barblen / len
  }
  # The arrow's frame in window coordinates: along the shaft, into the
  # screen, and across.
  frame <- orthonormal(rbind(along, c(0, 0, -1), c(1, 0, 0)), 1:3)
  across <- frame[2, ]
  barbs <- if (type == "lines") n else 2L
  phi <- seq(pi / barbs, 2 * pi - pi / barbs, length.out = barbs)
  foot <- w1 + s * cos(theta) * (w0 - w1)
  tips <- t(vapply(phi, function(a) {
    foot + barblen * sin(theta) * as.vector(rotate3d(across, a, along[1], along[2], along[3]))
  }, numeric(3)))
  to_user <- function(p) rgl.window2user(p[, 1], p[, 2], p[, 3], projection = projection)
  if (type == "lines") {
    pts <- rbind(w0, w1)
    for (k in seq_len(barbs)) pts <- rbind(pts, w1, tips[k, ])
    pts <- to_user(pts)
    if (!plot) return(pts)
    return(drawn(segments3d(pts, ...)))
  }
  # The outline: head, barb, shaft, base (its middle too), shaft, barb, head.
  mid <- (tips[1, ] + tips[2, ]) / 2
  shaft2 <- mid + width * (tips[2, ] - mid)
  shaft1 <- mid + width * (tips[1, ] - mid)
  outline <- rbind(w1, tips[2, ], shaft2, w0 + shaft2 - mid, w0, w0 + shaft1 - mid, shaft1,
                   tips[1, ], w1)
  if (type == "flat") {
    tri <- triangulate(outline[-9, 1], outline[-9, 2])
    attr(tri, "nextvert") <- NULL
    user <- to_user(outline[-9, ])
    mesh <- tmesh3d(rbind(t(user), 1), tri)
    if (!plot) return(user)
    return(drawn(shade3d(mesh, ...)))
  }
  # In the arrow's frame: u along the shaft, v into the screen, w across.
  local <- outline %*% t(frame)
  if (type == "extrusion") {
    depth <- thickness * sqrt(sum((local[2, ] - local[8, ])^2))
    mesh <- extrude3d(local[-9, 1], local[-9, 3], thickness = depth)
    uvw <- rbind(mesh$vb[1, ], mesh$vb[3, ] + local[1, 2] - depth / 2, mesh$vb[2, ])
  } else {
    centre <- local[1, 3]
    profile <- local[5:9, ]
    mesh <- turn3d(profile[, 1], abs(profile[, 3] - centre), n = n)
    uvw <- rbind(mesh$vb[1, ], mesh$vb[3, ] + local[1, 2], mesh$vb[2, ] + centre)
  }
  win <- t(t(frame) %*% uvw)
  mesh$vb <- rbind(t(to_user(win)), 1)
  mesh$material <- fix_material_names(list())
  if (!plot) return(mesh)
  drawn(shade3d(mesh, ...))
}

check_point <- function(p, name) {
  if (!is.numeric(p) || length(p) != 3L || any(!is.finite(p))) {
    stop_arg(name, "must be a point: 3 finite numbers")
  }
  as.double(p)
}
