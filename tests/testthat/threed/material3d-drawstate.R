# depth_test, depth_mask, blend and polygon_offset: a multiplying translucent quad, a
# quad drawn over everything, an opaque one with depth_mask = FALSE (which rgl 1.0.1
# stores all the same), and a quad pulled forward.
bg3d("white")
view3d(0, 0, fov = 0)
points3d(c(-2, 2), c(-2, 2), c(-1, 1), col = "white")
quads3d(c(-1.8, -0.2, -0.2, -1.8), c(-1.8, -1.8, -0.2, -0.2), rep(0.5, 4), col = "orange",
        lit = FALSE)
quads3d(c(-1.4, 0.2, 0.2, -1.4), c(-1.4, -1.4, 0.2, 0.2), rep(-0.5, 4), col = "blue",
        lit = FALSE, depth_test = "always")
quads3d(c(0.2, 1.8, 1.8, 0.2), c(-1.8, -1.8, -0.2, -0.2), rep(0.8, 4), col = "green",
        lit = FALSE, depth_mask = FALSE)
quads3d(c(0.6, 1.4, 1.4, 0.6), c(-1.4, -1.4, -0.6, -0.6), rep(0, 4), col = "red", lit = FALSE)
quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0.9, 4), col = "grey50", alpha = 0.6,
        lit = FALSE, blend = c("dst_color", "zero"))
# Quads just behind another, pulled in front of it by negative polygon offsets: too
# little units (the depth buffer's steps) and enough.
quads3d(c(-1.8, 1.8, 1.8, -1.8), c(0.4, 0.4, 1.8, 1.8), rep(0, 4), col = "yellow", lit = FALSE)
quads3d(c(-1.4, -0.2, -0.2, -1.4), c(0.8, 0.8, 1.4, 1.4), rep(-0.05, 4), col = "purple",
        lit = FALSE, polygon_offset = c(0, -5e5))
quads3d(c(0.2, 1.4, 1.4, 0.2), c(0.8, 0.8, 1.4, 1.4), rep(-0.05, 4), col = "purple",
        lit = FALSE, polygon_offset = c(0, -1e9))
