# points3d after open3d(): black 3-pixel points (r3dDefaults), a red block, a size-8 row.
x <- rep(seq(-1, 1, length.out = 9), 9)
y <- rep(seq(-1, 1, length.out = 9), each = 9)
points3d(x, y, 0)
points3d(x[1:20] / 2, y[1:20] / 2, 0.5, color = "red")
points3d(seq(-1, 1, length.out = 5), 1.3, 0, size = 8, color = "blue")
