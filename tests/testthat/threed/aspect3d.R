# aspect3d(): a box three times as long in z shown as 1 : 1 : 0.5.
x <- c(0, 1, 0, 1, 0, 1, 0, 1)
y <- c(0, 0, 2, 2, 0, 0, 2, 2)
z <- c(0, 0, 0, 0, 3, 3, 3, 3)
plot3d(x, y, z, type = "s", col = "purple", aspect = FALSE)
aspect3d(1, 1, 0.5)
