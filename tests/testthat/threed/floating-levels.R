# Margin text at several lines, levels and positions along the edge, floating, in a view
# turned after it is drawn.
points3d(c(0, 4), c(0, 2), c(0, 1), size = 5)
axes3d()
mtext3d(c("l0", "l2", "l4"), "x+", at = c(1, 2, 3), line = c(0, 2, 4), floating = TRUE,
        color = "blue")
mtext3d("lev2", "y", line = 1, level = 2, floating = TRUE, color = "red")
mtext3d("zlo", "z", at = -Inf, line = 1, floating = TRUE)
view3d(theta = 200, phi = 40)
