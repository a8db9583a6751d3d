# grid3d() on three sides of a persp3d() plot, as in rgl's example (without noise).
x <- 1:10
y <- 1:10
z <- matrix(outer(x - 5, y - 5), 10, 10)
persp3d(x, y, z, col = "red", alpha = 0.7, aspect = c(1, 1, 0.5))
grid3d(c("x", "y+", "z"))
