# The bbox axes (axes3d()) with titles: main and sub fixed, axis labels floating.
x <- c(-1, 1, 1, -1, 0)
y <- c(-1, -1, 1, 1, 0)
z <- c(0, 0, 0, 0, 1)
points3d(x, y, z, size = 6, color = "darkgreen")
axes3d()
title3d("main", "sub", "xlab", "ylab", "zlab")
