# persp3d.function of a parametric surface (slim, tlim): a torus.
f <- function(s, t) {
  r <- 1 + 0.4 * cos(2 * pi * t)
  cbind(r * cos(2 * pi * s), r * sin(2 * pi * s), 0.4 * sin(2 * pi * t))
}
persp3d(f, slim = c(0, 1), tlim = c(0, 1), n = c(40, 20), col = "orange",
        axes = FALSE, box = FALSE, xlab = "", ylab = "", zlab = "")
