# An extruded "L" and a solid of revolution.
set.seed(1)  # rgl triangulates at random
shade3d(extrude3d(c(0, 2, 2, 1, 1, 0), c(0, 0, 1, 1, 2, 2), thickness = 0.5), col = "orange")
vase <- turn3d(c(0, 0.2, 1, 1.5, 2.5, 3), c(0, 0.8, 1, 0.5, 0.6, 0), n = 24, smooth = TRUE)
shade3d(translate3d(vase, 3, 0, 0), col = "steelblue")
