# aspect3d(): a box three times as long in z as in x shown as 1 : 1 : 0.5 (the box
# drawn by box3d, without axes; points, as spheres keep their own shape under a scale).
x <- c(0, 1, 0, 1, 0, 1, 0, 1)
y <- c(0, 0, 2, 2, 0, 0, 2, 2)
z <- c(0, 0, 0, 0, 3, 3, 3, 3)
plot3d(x, y, z, size = 8, col = "purple", aspect = FALSE, axes = FALSE)
aspect3d(1, 1, 0.5)
box3d()
