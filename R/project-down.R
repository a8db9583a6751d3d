#' A projection that looks down a direction
#'
#' rgl 1.x's `projectDown()`: a 4 x 4 matrix `P` such that the first two
#' coordinates of `asEuclidean(x %*% P)` (row vectors, as rgl multiplies
#' them) are the projection of the points `x` into a plane seen from above,
#' `up` being the direction taken as up; the third is the height along
#' `up`. Its rows are an orthonormal frame made from `up`, then the x and y
#' axes (Gram-Schmidt), turned to be right-handed.
#'
#' @param up The up direction: 3 Euclidean or 4 homogeneous coordinates.
#' @return A 4 x 4 matrix.
#' @seealso [asEuclidean()], [rgl.user2window()]
#' @examples
#' P <- projectDown(c(0, 0, 1))   # looking down the z axis
#' P
#' asEuclidean(cbind(1, 2, 3, 1) %*% P)   # 1, 2 in the plane, height 3
#' P <- projectDown(c(1, 1, 1))
#' round(asEuclidean(rbind(c(1, 1, 1, 1), c(1, -1, 0, 1)) %*% P), 6)
#' @export
projectDown <- function(up) {
  if (!is.numeric(up) || anyNA(up) || any(!is.finite(up))) {
    stop_arg("up", "must be 3 (or 4 homogeneous) finite numbers")
  }
  if (length(up) == 4L) {
    if (up[4] == 0) stop_arg("up", "has a homogeneous coordinate of 0")
    up <- up[1:3] / up[4]
  } else if (length(up) != 3L) {
    stop_arg("up", "must be 3 (or 4 homogeneous) finite numbers")
  }
  frame <- orthonormal(rbind(as.double(up), c(1, 0, 0), c(0, 1, 0)), 1:3)
  if (det(frame) < 0) frame[3, ] <- -frame[3, ]
  out <- cbind(rbind(t(frame[c(2, 3, 1), ]), 0), c(0, 0, 0, 1))
  dimnames(out) <- NULL
  out
}
