# material3d() persists: later shapes take it; a call's own arguments do not stay.
bg3d("grey85")
material3d(color = "darkred", lwd = 2)
segments3d(c(-1, 1, -1, 1), c(-1, -1, 1, 1), 0)
lines3d(c(-1, 0, 1), c(0, 0.6, 0), 0, color = "navy")
points3d(c(-0.5, 0.5), -0.5, 0, size = 9)
quads3d(c(-0.3, 0.3, 0.3, -0.3), c(-0.3, -0.3, 0.3, 0.3), -0.2, lit = FALSE)
