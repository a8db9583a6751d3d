# legend3d(): a base-graphics legend as the flat background of the scene.
x <- c(-1, 0, 1, 0.5)
y <- c(0, 1, -1, 0.5)
z <- c(0, 0.5, 1, -1)
spheres3d(x, y, z, radius = 0.2, color = c("red", "blue", "red", "blue"))
legend3d("topright", legend = c("first", "second"), pch = 16, col = c("red", "blue"),
         cex = 1.2, inset = c(0.02))
