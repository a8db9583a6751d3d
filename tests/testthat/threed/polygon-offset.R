# polygon_offset = 1 on tilted filled quads with lines lying on them: segments3d() grid
# lines and the same quads drawn again as lines (front = back = "lines", lwd wide, as
# persp3d's example draws its grid). The right quad's vertices run the other way, so
# the viewer sees the front of one and the back of the other; polygon-offset-below.R
# is the same scene seen from the other side.
view3d(theta = 20, phi = -60, fov = 30)
for (x0 in c(-1.8, 0.2)) {
  x <- c(x0, x0 + 1.6, x0 + 1.6, x0)
  y <- c(-1, -1, 1, 1)
  if (x0 > 0) {
    x <- rev(x)
    y <- rev(y)
  }
  quads3d(x, y, 0.4 * x, col = if (x0 > 0) "orange" else "lightblue", polygon_offset = 1)
  quads3d(x, y, 0.4 * x, front = "lines", back = "lines", lit = FALSE, col = "black")
  at <- seq(-0.6, 0.6, by = 0.3)
  xs <- rep(c(x0, x0 + 1.6), length(at))
  segments3d(xs, rep(at, each = 2), 0.4 * xs, col = "red")
}
