# 3D sprites placed by pos (below, left, above, right of their centres) and adj, with
# an identity userMatrix, around black reference points.
pts <- cbind(c(-2, 2, -2, 2), c(-2, -2, 2, 2), 0)
points3d(pts, col = "black", size = 6)
points3d(c(-4, 4), c(-4, 4), c(-1, 1), col = "white")
s <- shade3d(tetrahedron3d(), col = "darkgreen", lit = FALSE)
sprites3d(pts, radius = 0.6, shapes = s, userMatrix = diag(4), pos = 1:4, offset = 0.5)
t <- shade3d(octahedron3d(), col = "orange")
sprites3d(0, 0, 0, radius = 0.8, shapes = t, adj = c(0, 1, 0.5))
