# Floating margin text follows the bbox's ticks: the axis labels (title3d) are drawn in
# the default view, then the view turns so that the bbox puts its ticks on other edges.
x <- c(-1, 1, 1, -1, 0)
y <- c(-1, -1, 1, 1, 0)
z <- c(0, 0, 0, 0, 1)
points3d(x, y, z, size = 6, color = "darkgreen")
axes3d()
title3d("main", "sub", "xlab", "ylab", "zlab")
view3d(theta = 130, phi = 25)
