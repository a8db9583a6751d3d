#' Transformations in homogeneous coordinates
#'
#' rgl's 4 x 4 transformation matrices, which multiply row vectors of
#' homogeneous coordinates `(x, y, z, w)` from the right (the point is `(x/w,
#' y/w, z/w)`): `identityMatrix()`, `scaleMatrix(x, y, z)` (multiplies each
#' coordinate), `translationMatrix(x, y, z)` (adds to them) and
#' `rotationMatrix(angle, x, y, z)` (`angle` radians about the axis `(x, y,
#' z)`; or a 3 x 3 `matrix` made 4 x 4, or a 4 x 4 one returned as it is).
#' Compose them by matrix multiplication: `A %*% B` applies `A` first.
#'
#' `translate3d()`, `scale3d()`, `rotate3d()` and `transform3d(obj, matrix)`
#' (the same as `rotate3d(obj, matrix = matrix)`) apply them to a point
#' (`c(x, y, z)`), a matrix of points (n x 3 euclidean or n x 4 homogeneous
#' rows) or a mesh, whose normals follow (turned by the inverse transpose,
#' so that they stay perpendicular to the faces, and made unit length).
#' `asHomogeneous()` and `asEuclidean()` convert n x 3 and n x 4 rows (or
#' vectors of them); `asHomogeneous2()` and `asEuclidean2()` do the same for
#' 3 x n and 4 x n columns, the shape of a mesh's `vb`.
#'
#' @param x,y,z Factors, translations or the axis of rotation; for the
#'   conversions, the coordinates.
#' @param angle The angle of rotation, in radians.
#' @param matrix A 3 x 3 or 4 x 4 matrix.
#' @param obj A point, matrix of points, or `mesh3d` (or `shapelist3d`)
#'   object.
#' @param ... Passed to the methods.
#' @return The matrices; the transformed object, of the same kind.
#' @examples
#' rotationMatrix(pi / 2, 1, 0, 0)
#' x <- asHomogeneous(c(2, 0, 0))
#' asEuclidean(x %*% rotationMatrix(pi / 4, 0, 1, 0))
#' rotate3d(c(2, 0, 0), pi / 4, 0, 1, 0)
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(rotate3d(scale3d(cube3d(col = "orange"), 1, 2, 0.5), pi / 6, 0, 0, 1))
#' close3d()
#' @name transforms3d
NULL

#' @rdname transforms3d
#' @export
identityMatrix <- function() diag(4)

#' @rdname transforms3d
#' @export
scaleMatrix <- function(x, y, z) {
  s <- check_triple(x, y, z)
  diag(c(s, 1))
}

#' @rdname transforms3d
#' @export
translationMatrix <- function(x, y, z) {
  t <- check_triple(x, y, z)
  m <- diag(4)
  m[4, 1:3] <- t
  m
}

#' @rdname transforms3d
#' @export
rotationMatrix <- function(angle, x, y, z, matrix) {
  if (missing(matrix)) {
    angle <- check_number(angle, "angle")
    axis <- check_triple(x, y, z)
    if (angle == 0) return(identityMatrix())
    len <- sqrt(sum(axis^2))
    if (len == 0) stop_arg("x", "and 'y', 'z' must give a non-zero axis")
    u <- axis / len
    c <- cos(angle)
    s <- sin(angle)
    # Rodrigues' rotation, as a column-vector matrix (rgl's convention).
    cross <- rbind(c(0, -u[3], u[2]), c(u[3], 0, -u[1]), c(-u[2], u[1], 0))
    matrix <- (1 - c) * outer(u, u) + c * diag(3) + s * cross
  }
  check_transform(matrix, "matrix", three = TRUE)
}

# x, y, z: three finite numbers (one each).
check_triple <- function(x, y, z) {
  c(check_number(x, "x"), check_number(y, "y"), check_number(z, "z"))
}

# A 4 x 4 transformation; with `three`, a 3 x 3 one becomes 4 x 4.
check_transform <- function(m, name, three = FALSE) {
  if (!is.numeric(m) || !is.matrix(m) || anyNA(m) ||
      !(all(dim(m) == 4L) || (three && all(dim(m) == 3L)))) {
    stop_arg(name, if (three) "must be a 3 x 3 or 4 x 4 numeric matrix" else
      "must be a 4 x 4 numeric matrix")
  }
  if (nrow(m) == 3L) m <- cbind(rbind(m, 0), c(0, 0, 0, 1))
  m
}

#' @rdname transforms3d
#' @export
asHomogeneous <- function(x) {
  if (!is.numeric(x)) stop_arg("x", "must be numeric")
  if (is.matrix(x)) {
    if (ncol(x) == 3L) return(cbind(x, 1))
    if (ncol(x) == 4L) return(x)
  } else {
    if (length(x) %% 3L == 0L) return(cbind(matrix(x, ncol = 3, byrow = TRUE), 1))
    if (length(x) %% 4L == 0L) return(matrix(x, ncol = 4, byrow = TRUE))
  }
  stop_arg("x", "must be n x 3 or n x 4, or a vector of 3 or 4 values a point")
}

#' @rdname transforms3d
#' @export
asEuclidean <- function(x) {
  if (!is.numeric(x)) stop_arg("x", "must be numeric")
  if (is.matrix(x)) {
    if (ncol(x) == 4L) return(x[, 1:3, drop = FALSE] / x[, 4])
    if (ncol(x) == 3L) return(x)
  } else {
    if (length(x) %% 4L == 0L) return(asEuclidean(matrix(x, ncol = 4, byrow = TRUE)))
    if (length(x) %% 3L == 0L) return(matrix(x, ncol = 3, byrow = TRUE))
  }
  stop_arg("x", "must be n x 3 or n x 4, or a vector of 3 or 4 values a point")
}

#' @rdname transforms3d
#' @export
asHomogeneous2 <- function(x) {
  if (!is.numeric(x)) stop_arg("x", "must be numeric")
  if (is.matrix(x)) {
    if (nrow(x) == 3L) return(rbind(x, 1))
    if (nrow(x) == 4L) return(x)
  } else {
    if (length(x) %% 3L == 0L) return(rbind(matrix(x, nrow = 3), 1))
    if (length(x) %% 4L == 0L) return(matrix(x, nrow = 4))
  }
  stop_arg("x", "must be 3 x n or 4 x n, or a vector of 3 or 4 values a point")
}

#' @rdname transforms3d
#' @export
asEuclidean2 <- function(x) {
  if (!is.numeric(x)) stop_arg("x", "must be numeric")
  if (is.matrix(x)) {
    if (nrow(x) == 4L) return(rbind(x[1, ] / x[4, ], x[2, ] / x[4, ], x[3, ] / x[4, ]))
    if (nrow(x) == 3L) return(x)
  } else {
    if (length(x) %% 4L == 0L) return(asEuclidean2(matrix(x, nrow = 4)))
    if (length(x) %% 3L == 0L) return(matrix(x, nrow = 3))
  }
  stop_arg("x", "must be 3 x n or 4 x n, or a vector of 3 or 4 values a point")
}

#' @rdname transforms3d
#' @export
translate3d <- function(obj, x, y, z, ...) UseMethod("translate3d")

#' @rdname transforms3d
#' @export
scale3d <- function(obj, x, y, z, ...) UseMethod("scale3d")

#' @rdname transforms3d
#' @export
rotate3d <- function(obj, angle, x, y, z, matrix, ...) UseMethod("rotate3d")

#' @rdname transforms3d
#' @export
transform3d <- function(obj, matrix, ...) {
  rotate3d(obj, matrix = matrix, ...)
}

# A point (3 or 4 values) or rows of them, times the 4 x 4 `m`, in the shape
# it came (euclidean rows stay euclidean).
transform_rows <- function(obj, m) {
  if (!is.numeric(obj)) stop_arg("obj", "must be numeric points or a mesh")
  cols <- if (is.matrix(obj)) ncol(obj) else length(obj)
  if (cols == 3L) return(asEuclidean(asHomogeneous(obj) %*% m))
  if (cols == 4L) return(if (is.matrix(obj)) obj %*% m else matrix(obj, nrow = 1) %*% m)
  stop_arg("obj", "must be a point (3 or 4 values) or a matrix of n x 3 or n x 4 points")
}

#' @export
translate3d.default <- function(obj, x, y, z, ...) {
  transform_rows(obj, translationMatrix(x, y, z))
}

#' @export
scale3d.default <- function(obj, x, y, z, ...) {
  transform_rows(obj, scaleMatrix(x, y, z))
}

#' @export
rotate3d.default <- function(obj, angle, x, y, z, matrix, ...) {
  transform_rows(obj, rotation_of(angle, x, y, z, matrix))
}

rotation_of <- function(angle, x, y, z, matrix) {
  if (missing(matrix) || is.null(matrix)) {
    rotationMatrix(angle, x, y, z)
  } else {
    rotationMatrix(matrix = matrix)
  }
}

# The mesh's vertices times `m`; its normals turned by the inverse
# transpose of m's 3 x 3 part (which keeps them perpendicular to the faces
# under any invertible transform) and made unit length again.
transform_mesh <- function(mesh, m) {
  check_mesh(mesh, "obj")
  vb <- mesh$vb
  if (nrow(vb) == 3L) vb <- rbind(vb, 1)
  mesh$vb <- t(m) %*% vb
  dimnames(mesh$vb) <- NULL
  normals <- mesh$normals
  if (!is.null(normals)) {
    linear <- m[1:3, 1:3]
    inverse <- tryCatch(solve(linear), error = function(e) NULL)
    if (is.null(inverse)) {
      mesh$normals <- NULL
    } else {
      n <- inverse %*% normals[1:3, , drop = FALSE]
      n <- n / rep(sqrt(colSums(n^2)), each = 3)
      dimnames(n) <- NULL
      mesh$normals <- if (nrow(normals) == 4L) rbind(n, 1) else n
    }
  }
  mesh
}

#' @export
translate3d.mesh3d <- function(obj, x, y, z, ...) {
  transform_mesh(obj, translationMatrix(x, y, z))
}

#' @export
scale3d.mesh3d <- function(obj, x, y, z, ...) {
  transform_mesh(obj, scaleMatrix(x, y, z))
}

#' @export
rotate3d.mesh3d <- function(obj, angle, x, y, z, matrix, ...) {
  transform_mesh(obj, rotation_of(angle, x, y, z, matrix))
}

#' @export
translate3d.shapelist3d <- function(obj, x, y, z, ...) {
  m <- translationMatrix(x, y, z)
  restructure_shapelist(obj, lapply(obj, rotate3d, matrix = m))
}

#' @export
scale3d.shapelist3d <- function(obj, x, y, z, ...) {
  m <- scaleMatrix(x, y, z)
  restructure_shapelist(obj, lapply(obj, rotate3d, matrix = m))
}

#' @export
rotate3d.shapelist3d <- function(obj, angle, x, y, z, matrix, ...) {
  m <- rotation_of(angle, x, y, z, matrix)
  restructure_shapelist(obj, lapply(obj, rotate3d, matrix = m))
}

restructure_shapelist <- function(old, items) {
  attributes(items) <- attributes(old)
  items
}
