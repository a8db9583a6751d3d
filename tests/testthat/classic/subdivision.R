# After rgl 0.64-13 demo/subdivision.r (Daniel Adler): a square ring made of quads,
# smoothed by 0, 1, 2 and 3 steps of subdivision, shown side by side: each in red, inside
# a grey translucent wire copy of the unsmoothed ring. The mesh and the smoothing (a
# Catmull-Clark scheme) are this script's own; the drawing calls are the demo's.
# Exercises: rgl.clear(), rgl.clear(type = "bbox"), rgl.clear(type = "lights");
# rgl.bg(color = "gray"); rgl.light(); rgl.quads with front = "lines", back = "lines",
# alpha = 0.5, color = "gray30"; rgl.quads(color = "red") of up to 2048 quads.

# The ring: the 3 x 3 block of unit cubes without its middle one, as a closed quad mesh
# with shared vertices (vb: 3 x nv coordinates, ib: 4 x nq indices, faces outward).
ring_mesh <- function() {
  cells <- subset(expand.grid(i = 0:2, j = 0:2), !(i == 1 & j == 1))
  filled <- function(i, j) any(cells$i == i & cells$j == j)
  faces <- list()
  for (k in seq_len(nrow(cells))) {
    x0 <- cells$i[k] - 1.5
    y0 <- cells$j[k] - 1.5
    box <- list(c(0, 0, 1), c(0, 0, -1), c(1, 0, 0), c(-1, 0, 0), c(0, 1, 0), c(0, -1, 0))
    for (n in box) {
      if (n[3] == 0 && filled(cells$i[k] + n[1], cells$j[k] + n[2])) next
      # The square of the cube's side facing n: its two spanning axes are the others.
      span <- which(n == 0)
      centre <- c(x0 + 0.5, y0 + 0.5, 0) + 0.5 * n
      corner <- function(a, b) {
        p <- centre
        p[span[1]] <- p[span[1]] + a
        p[span[2]] <- p[span[2]] + b
        p
      }
      quad <- cbind(corner(-0.5, -0.5), corner(0.5, -0.5), corner(0.5, 0.5), corner(-0.5, 0.5))
      normal <- function(q) {
        u <- q[, 2] - q[, 1]
        v <- q[, 3] - q[, 1]
        c(u[2] * v[3] - u[3] * v[2], u[3] * v[1] - u[1] * v[3], u[1] * v[2] - u[2] * v[1])
      }
      if (sum(normal(quad) * n) < 0) quad <- quad[, 4:1]
      faces[[length(faces) + 1]] <- quad
    }
  }
  points <- do.call(cbind, faces)
  key <- apply(round(points, 6), 2, paste, collapse = ",")
  unique_key <- unique(key)
  list(vb = points[, match(unique_key, key)], ib = matrix(match(key, unique_key), 4))
}

# One Catmull-Clark step: face points, edge points, moved old vertices, four quads per face.
smooth_mesh <- function(mesh) {
  vb <- mesh$vb
  ib <- mesh$ib
  nv <- ncol(vb)
  nq <- ncol(ib)
  face_pt <- sapply(seq_len(nq), function(f) rowMeans(vb[, ib[, f]]))
  # Edges as sorted vertex pairs; each closed-mesh edge has two faces.
  from <- as.vector(ib)
  to <- as.vector(ib[c(2, 3, 4, 1), ])
  face_of <- rep(seq_len(nq), each = 4)
  lo <- pmin(from, to)
  hi <- pmax(from, to)
  edge_key <- lo * (nv + 1) + hi
  edges <- unique(edge_key)
  edge_id <- match(edge_key, edges)
  ne <- length(edges)
  edge_pt <- matrix(0, 3, ne)
  edge_mid <- matrix(0, 3, ne)
  for (k in seq_along(from)) {
    e <- edge_id[k]
    edge_pt[, e] <- edge_pt[, e] + face_pt[, face_of[k]] / 4
    edge_mid[, e] <- (vb[, from[k]] + vb[, to[k]]) / 2
  }
  edge_pt <- edge_pt + edge_mid / 2
  # Old vertices: (F + 2 R + (n - 3) P) / n with n faces around the vertex.
  f_sum <- matrix(0, 3, nv)
  r_sum <- matrix(0, 3, nv)
  valence <- tabulate(from, nv)
  for (k in seq_along(from)) {
    f_sum[, from[k]] <- f_sum[, from[k]] + face_pt[, face_of[k]]
    r_sum[, from[k]] <- r_sum[, from[k]] + edge_mid[, edge_id[k]]
    r_sum[, to[k]] <- r_sum[, to[k]] + edge_mid[, edge_id[k]]
  }
  n <- matrix(valence, 3, nv, byrow = TRUE)
  moved <- (f_sum / n + 2 * (r_sum / (2 * n)) + (n - 3) * vb) / n
  # New quads: corner, next edge point, face point, previous edge point.
  new_ib <- matrix(0L, 4, 4 * nq)
  for (f in seq_len(nq)) {
    for (j in 1:4) {
      k <- (f - 1) * 4 + j
      prev <- (f - 1) * 4 + ((j + 2) %% 4) + 1
      new_ib[, k] <- c(ib[j, f], nv + nq + edge_id[k], nv + f, nv + nq + edge_id[prev])
    }
  }
  # Vertices: the moved old ones, then the face points, then the edge points.
  list(vb = cbind(moved, face_pt, edge_pt), ib = new_ib)
}

translated <- function(mesh, dx) {
  mesh$vb[1, ] <- mesh$vb[1, ] + dx
  mesh
}

draw_quads <- function(mesh, ...) {
  rgl.quads(mesh$vb[1, mesh$ib], mesh$vb[2, mesh$ib], mesh$vb[3, mesh$ib], ...)
}

rgl.clear()
rgl.clear(type = "bbox")
rgl.clear(type = "lights")
rgl.bg(color = "gray")
rgl.light()
ring <- ring_mesh()
offsets <- c(-5.5, -1.75, 1.75, 5.5)
for (depth in 0:3) {
  part <- translated(ring, offsets[depth + 1])
  draw_quads(part, color = "gray30", front = "lines", alpha = 0.5, back = "lines")
  smoothed <- part
  for (step in seq_len(depth)) smoothed <- smooth_mesh(smoothed)
  draw_quads(smoothed, color = "red")
}
