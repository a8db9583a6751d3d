# Fixed axes (axis3d through axes3d with edge codes) and box3d around points.
x <- rep(c(-1, 1), each = 4)
y <- rep(c(-2, 2, -2, 2), 2)
z <- rep(c(0, 0, 3, 3), 2)
points3d(x, y, z, size = 5, color = "red")
axes3d(c("x", "y+", "z--"), nticks = 4)
box3d(color = "grey50")
axis3d("x++", at = c(-0.5, 0.5), labels = c("a", "b"), color = "blue")
