# Numbering-free views of a mesh, and a grid mesh, for comparing the mesh tools of
# rglvtk (test-mesh-tools.R, test-contours3d.R) with rgl's values, which
# tools/rexports-rgl-values.R computes with these same functions. Plain R: the tool
# sources this file under rgl, without testthat.

# The mesh's triangles as their corners' coordinates, each from its lowest corner
# in its own order, the triangles sorted: equal for meshes that draw the same.
triangle_set <- function(m) {
  v <- t(m$vb[1:3, , drop = FALSE] / rep(m$vb[4, ], each = 3))
  tris <- lapply(seq_len(ncol(m$it)), function(k) {
    corners <- v[m$it[, k], , drop = FALSE]
    first <- order(corners[, 1], corners[, 2], corners[, 3])[1]
    as.vector(t(corners[c(first, first %% 3 + 1, (first + 1) %% 3 + 1), ]))
  })
  t <- round(do.call(rbind, tris), 10)
  t[do.call(order, as.data.frame(t)), , drop = FALSE]
}

# The rows of a triangle set whose corners are all different (a cut through a
# vertex leaves zero-area triangles, whose corner order does not matter).
proper <- function(t) {
  same <- function(a, b) rowSums(abs(t[, a] - t[, b])) == 0
  t[!(same(1:3, 4:6) | same(4:6, 7:9) | same(1:3, 7:9)), , drop = FALSE]
}

mesh_area <- function(m) {
  v <- t(m$vb[1:3, , drop = FALSE] / rep(m$vb[4, ], each = 3))
  a <- v[m$it[1, ], , drop = FALSE]
  u <- v[m$it[2, ], , drop = FALSE] - a
  w <- v[m$it[3, ], , drop = FALSE] - a
  cr <- cbind(u[, 2] * w[, 3] - u[, 3] * w[, 2], u[, 3] * w[, 1] - u[, 1] * w[, 3],
              u[, 1] * w[, 2] - u[, 2] * w[, 1])
  sum(sqrt(rowSums(cr^2))) / 2
}

# A mesh of the grid of heights z (x varying fastest), two triangles a cell:
# tools/rexports-rgl-values.R builds it with rgl, so that both packages contour one mesh.
grid_mesh <- function(z) {
  nx <- nrow(z)
  ny <- ncol(z)
  vb <- rbind(rep(seq_len(nx), ny), rep(seq_len(ny), each = nx), as.vector(z), 1)
  c1 <- as.vector(outer(seq_len(nx - 1), (seq_len(ny - 1) - 1) * nx, "+"))
  it <- rbind(c(c1, c1 + nx), c(c1 + 1, c1 + 1), c(c1 + nx, c1 + nx + 1))
  mesh3d(vertices = vb, triangles = it)
}
