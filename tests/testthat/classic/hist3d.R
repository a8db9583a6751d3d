# After rgl 0.64-13 demo/hist3d.r (the 3D histogram of Oleg Nenadic and Daniel Adler):
# its three scenes in turn, on one device: a single bin, the exploded bin, and the
# histogram of 2500 standard normal pairs. The picture is the last scene.
# Exercises: rgl.clear() of shapes, of type = "lights" and of type = "bbox" (a partial
# name of "bboxdeco"); rgl.bg(color = ) and the partial rgl.bg(col = ); the headlight
# rgl.light(); rgl.viewpoint(theta = 40, phi = 40), which later rgl.clear() calls keep;
# rgl.quads with one colour per vertex (col = rep(..., each = 4)) and translucent sides;
# rgl.lines in black. The histogram's height runs along rgl's y axis, as in the demo.

# Corners of the rectangle [x0, x1] x [y0, y1], going round it.
plan_x <- function(x) c(x[1], x[2], x[2], x[1])
plan_y <- function(y) c(y[1], y[1], y[2], y[2])

# One bin: bottom and sides in `sidecol` with `alpha`, an opaque top, black edges.
draw_bin <- function(x, y, height, alpha = 1, topcol = "#ff0000", sidecol = "#aaaaaa") {
  px <- plan_x(x)
  py <- plan_y(y)
  nxt <- c(2, 3, 4, 1)
  # Bottom, then one quad per side: two corners at the floor, two at the top.
  qx <- c(px, as.vector(rbind(px, px[nxt], px[nxt], px)))
  qy <- c(rep(0, 4), rep(c(0, 0, height, height), 4))
  qz <- c(py, as.vector(rbind(py, py[nxt], py[nxt], py)))
  rgl.quads(qx, qy, qz, col = rep(sidecol, each = 4), alpha = alpha)
  rgl.quads(px, rep(height, 4), py, col = rep(topcol, each = 4), alpha = 1)
  # The twelve edges: floor ring, top ring, four uprights (pairs of points).
  ring <- as.vector(rbind(1:4, nxt))
  ex <- c(px[ring], px[ring], rep(px, each = 2))
  ey <- c(rep(0, 8), rep(height, 8), rep(c(0, height), 4))
  ez <- c(py[ring], py[ring], rep(py, each = 2))
  rgl.lines(ex, ey, ez, col = "#000000")
}

# The relative frequencies of (x, y) on an nclass x nclass grid, drawn bin by bin.
draw_histogram <- function(x, y, nclass = "auto", alpha = 1, scale = 10) {
  if (nclass == "auto") nclass <- ceiling(sqrt(nclass.Sturges(x)))
  bx <- seq(min(x), max(x), length.out = nclass + 1)
  by <- seq(min(y), max(y), length.out = nclass + 1)
  for (i in seq_len(nclass)) {
    for (j in seq_len(nclass)) {
      share <- mean(x >= bx[i] & x < bx[i + 1] & y >= by[j] & y < by[j + 1])
      draw_bin(bx[i:(i + 1)], by[j:(j + 1)], scale * share, alpha = alpha)
    }
  }
}

# Scene 1: a single bin on a grey background, then the view from above and aside.
rgl.clear()
rgl.clear(type = "lights")
rgl.clear(type = "bbox")
rgl.bg(color = "gray")
rgl.light()
draw_bin(c(-0.5, 0.5), c(4.5, 5.5), 2, alpha = 0.6)
rgl.viewpoint(theta = 40, phi = 40)
rgl.bg(col = "#cccccc")

# Scene 2: the bin's six faces pulled apart by `gap`, in one rgl.quads call. As in the
# demo, the six alpha values recycle over the 24 vertices, not over the faces.
rgl.clear()
alpha <- 0.7
topcol <- "#ff0000"
sidecol <- "#aaaaaa"
gap <- 0.3
h <- 4
px <- plan_x(c(-1, 1))
py <- plan_y(c(-1, 1))
up <- c(0, 0, h, h)
fx <- c(px, px, rep(-1 - gap, 4), px, rep(1 + gap, 4), px)
fy <- c(rep(-gap, 4), up, up, up, up, rep(h + gap, 4))
fz <- c(py, rep(-1 - gap, 4), c(-1, 1, 1, -1), rep(1 + gap, 4), c(-1, 1, 1, -1), py)
rgl.quads(fx, fy, fz, col = rep(c(rep(sidecol, 5), topcol), each = 4),
          alpha = c(rep(alpha, 5), 1))
# Each face's border as four segments: corner k to corner k + 1 of every quad.
corner <- rep(seq(0, 20, by = 4), each = 8) + rep(c(1, 2, 2, 3, 3, 4, 4, 1), 6)
rgl.lines(fx[corner], fy[corner], fz[corner], col = "#000000")

# Scene 3: the histogram of 2500 pairs.
rgl.clear()
rgl.bg(col = "#cccccc")
set.seed(1000)
draw_histogram(rnorm(2500), rnorm(2500), alpha = 0.4, nclass = 7, scale = 30)
