# plot3d() of a function: persp3d.function with colours from a palette function.
f <- function(x, y) {
  r <- sqrt(x^2 + y^2)
  ifelse(r == 0, 10, 10 * sin(r) / r)
}
plot3d(f, col = colorRampPalette(c("blue", "white", "red")), n = 41,
       xlab = "X", ylab = "Y", zlab = "Sinc( r )",
       xlim = c(-10, 10), ylim = c(-10, 10), aspect = c(1, 1, 0.5))
