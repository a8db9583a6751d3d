# text3d() placement: pos 1 to 4 with offsets, and adj in x and y, at their anchors in
# the x-z plane, which r3dDefaults' user matrix shows upright (white points widen the
# box so that every label is inside the window).
points3d(c(-2, 2), 0, c(-2, 2), color = "white")
points3d(c(-1, 1, -1, 1, 0, 0), 0, c(1.2, 1.2, -1.2, -1.2, 0.4, -0.4), size = 6, color = "red")
text3d(-1, 0, 1.2, "below", pos = 1)
text3d(1, 0, 1.2, "left", pos = 2)
text3d(-1, 0, -1.2, "above", pos = 3, offset = 1)
text3d(1, 0, -1.2, "right", pos = 4, color = "blue")
text3d(0, 0, 0.4, "corner", adj = c(0, 0))
text3d(0, 0, -0.4, "top", adj = c(1, 1), cex = 1.5, color = "darkgreen")
