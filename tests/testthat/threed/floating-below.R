# Floating and fixed margin text seen from below and behind: the bbox's edges switch, the
# floating labels go with them, the fixed ones stay on their named edges.
x <- c(0, 2, 2, 0, 1)
y <- c(0, 0, 1, 1, 0.5)
z <- c(0, 0, 0, 0, 3)
points3d(x, y, z, size = 6, color = "blue")
bbox3d(color = c("#DDDDEE", "black"))
mtext3d("xfloat", "x", line = 3, floating = TRUE, color = "red")
mtext3d("xopp", "x--", line = 2, floating = TRUE, color = "purple")
mtext3d("yfix", "y+-", line = 2, level = 1, floating = FALSE)
mtext3d("zfloat", "z", at = Inf, line = 2, floating = TRUE, color = "darkgreen")
view3d(theta = -140, phi = -35)
