#' The part of a mesh facing one way
#'
#' rgl 1.x's `facing3d()`: turns `obj` into a mesh of triangles (quads split
#' along their first corner's diagonal) and keeps the triangles that are
#' counter-clockwise (`front = TRUE`) or clockwise (`front = FALSE`) when
#' projected by `P`, by default [projectDown()]`(up)`: the side of the
#' surface facing `up`. Triangles `P` flattens to a line or a point are
#' dropped when `strict = TRUE`, kept with either side otherwise. Vertices
#' no part of the mesh uses any more are dropped, with their normals,
#' texture coordinates and per-vertex colours; points and segments of the
#' mesh stay.
#'
#' @param obj A [mesh3d()] object, or anything [as.mesh3d()] takes.
#' @param up The direction taken as up: 3 Euclidean or 4 homogeneous
#'   coordinates.
#' @param P The 4 x 4 projection (rgl's convention: row vectors times `P`);
#'   the first two coordinates of the projection decide the turn.
#' @param front `TRUE` keeps the counter-clockwise triangles, `FALSE` the
#'   clockwise ones.
#' @param strict `TRUE` drops the triangles `P` flattens.
#' @return A mesh3d object of those triangles.
#' @seealso [projectDown()], [shade3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' d <- c(1, 1, 1) / sqrt(3)
#' shade3d(facing3d(icosahedron3d(), up = d, strict = FALSE), col = "yellow")
#' wire3d(facing3d(icosahedron3d(), up = d, front = FALSE), col = "black")
#' arrow3d(-2 * d, -d)
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
facing3d <- function(obj, up = c(0, 0, 1), P = projectDown(up), front = TRUE, strict = TRUE) {
  check_flag(front, "front")
  check_flag(strict, "strict")
  if (!is.numeric(P) || !identical(dim(P), c(4L, 4L)) || any(!is.finite(P))) {
    stop_arg("P", "must be a 4 x 4 matrix of finite numbers")
  }
  mesh <- triangle_mesh(if (inherits(obj, "mesh3d")) check_mesh(obj, "obj") else as.mesh3d(obj))
  it <- mesh$it
  if (is.null(it) || !ncol(it)) return(mesh)
  vb <- mesh$vb
  if (nrow(vb) == 3L) vb <- rbind(vb, 1)
  # Row vectors times P, as rgl's convention has it: columns times t(P).
  projected <- t(P) %*% vb
  u <- projected[1, ] / projected[4, ]
  v <- projected[2, ] / projected[4, ]
  a <- it[1, ]
  b <- it[2, ]
  c <- it[3, ]
  # Twice the signed area of each projected triangle: > 0 counter-clockwise.
  area <- (u[b] - u[a]) * (v[c] - v[a]) - (u[c] - u[a]) * (v[b] - v[a])
  keep <- if (front) area > 0 else area < 0
  if (!strict) keep <- keep | area == 0
  keep[is.na(keep)] <- FALSE
  mesh$it <- it[, keep, drop = FALSE]
  drop_unused_vertices(mesh)
}

# The mesh with its quads split into triangles (a b c d: a b c, a c d, after
# the mesh's own triangles), as rgl's as.tmesh3d() splits them.
triangle_mesh <- function(mesh) {
  ib <- mesh$ib
  if (is.null(ib) || !length(ib)) return(mesh)
  ib <- matrix(as.integer(ib), nrow = 4L)
  halves <- rbind(ib[c(1, 2, 3), , drop = FALSE], ib[c(1, 3, 4), , drop = FALSE])
  split <- matrix(halves, nrow = 3L)
  it <- if (is.null(mesh$it)) NULL else matrix(as.integer(mesh$it), nrow = 3L)
  mesh$it <- cbind(it, split)
  mesh$ib <- NULL
  mesh
}

# The mesh without the vertices none of its points, segments or faces uses,
# the others numbered anew; what is given per vertex (normals, texture
# coordinates, colours and alphas) follows them.
drop_unused_vertices <- function(mesh) {
  n <- ncol(mesh$vb)
  used <- seq_len(n) %in% c(mesh$ip, mesh$is, mesh$it, mesh$ib)
  if (all(used)) return(mesh)
  renumber <- cumsum(used)
  for (part in c("ip", "is", "it", "ib")) {
    x <- mesh[[part]]
    if (is.null(x)) next
    mesh[[part]] <- if (is.matrix(x)) {
      matrix(renumber[x], nrow = nrow(x))
    } else {
      renumber[x]
    }
  }
  mesh$vb <- mesh$vb[, used, drop = FALSE]
  for (part in c("normals", "texcoords")) {
    x <- mesh[[part]]
    if (is.matrix(x) && ncol(x) == n) mesh[[part]] <- x[, used, drop = FALSE]
  }
  for (part in c("color", "alpha")) {
    x <- mesh$material[[part]]
    if (length(x) == n) mesh$material[[part]] <- x[used]
  }
  mesh
}
