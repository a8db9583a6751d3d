# Fixed axes (axis3d through axes3d with edge names) on the far edges around
# points, and an axis with its own ticks and labels.
x <- rep(c(-1, 1), each = 4)
y <- rep(c(-2, 2, -2, 2), 2)
z <- rep(c(0, 0, 3, 3), 2)
points3d(x, y, z, size = 5, color = "red")
axes3d(c("x++", "y+-", "z-+"), nticks = 4)
axis3d("x--", at = c(-0.5, 0.5), labels = c("a", "b"), color = "blue")
