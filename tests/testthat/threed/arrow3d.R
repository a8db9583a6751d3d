# The four kinds of arrow, laid out in the screen's plane.
set.seed(1)  # rgl triangulates at random
points3d(c(0, 3), c(0, 3), c(0, 3), color = "white")
arrow3d(c(0, 0, 0), c(1, 1, 1), col = "red")
arrow3d(c(1, 0, 0), c(2, 1, 1), type = "flat", col = "blue")
arrow3d(c(2, 0, 0), c(3, 1, 1), type = "rotation", col = "green")
arrow3d(c(0, 2, 0), c(1.5, 3, 1), type = "lines", n = 4, col = "black")
