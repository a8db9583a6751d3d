#' The Gram-Schmidt algorithm
#'
#' Makes the rows `v1, v2, v3` orthonormal, in the precedence `order`
#' gives: row `order[1]` is only normalised, row `order[2]` is made
#' orthogonal to it within their span, and row `order[3]` orthogonal to
#' both. A row that vanishes (a rank 2 input) is replaced by the cross
#' product of the other two, so the result has rank 3; a rank 1 input is
#' likely to fail, as in rgl.
#'
#' @param v1,v2,v3 Three vectors of length 3 (rows).
#' @param order The precedence of the rows: a permutation of `1:3`.
#' @return A 3 x 3 matrix whose rows are the orthonormalised `v1, v2, v3`.
#' @examples
#' A <- matrix(c(2, 0, 0,  1, 1, 0,  1, 1, 1), 3, 3, byrow = TRUE)
#' G <- GramSchmidt(A[1, ], A[2, ], A[3, ])
#' G
#' round(G %*% t(G), 12)  # the identity
#' # Keep the middle row's direction
#' GramSchmidt(A[1, ], A[2, ], A[3, ], order = c(2, 1, 3))
#' @export
GramSchmidt <- function(v1, v2, v3, order = 1:3) {
  rows <- list(v1 = v1, v2 = v2, v3 = v3)
  for (name in names(rows)) {
    v <- rows[[name]]
    if (!is.numeric(v) || length(v) != 3L || any(!is.finite(v))) {
      stop_arg(name, "must be 3 finite numbers")
    }
  }
  if (!is.numeric(order) || length(order) != 3L || anyNA(order) ||
      !setequal(order, 1:3)) {
    stop_arg("order", "must be a permutation of 1:3")
  }
  order <- as.integer(order)
  a <- do.call(rbind, lapply(rows, as.double))[order, , drop = FALSE]
  cross <- function(u, v) c(u[2] * v[3] - u[3] * v[2], u[3] * v[1] - u[1] * v[3],
                            u[1] * v[2] - u[2] * v[1])
  vanishes <- function(v) isTRUE(all.equal(as.numeric(v), c(0, 0, 0)))
  unit <- function(v) v / sqrt(sum(v^2))
  e1 <- a[1, ]
  if (vanishes(e1)) e1 <- cross(a[2, ], a[3, ])
  e1 <- unit(e1)
  e2 <- a[2, ] - sum(a[2, ] * e1) * e1
  if (vanishes(e2)) e2 <- cross(a[3, ], e1)
  e2 <- unit(e2)
  e3 <- a[3, ] - sum(a[3, ] * e1) * e1 - sum(a[3, ] * e2) * e2
  if (vanishes(e3)) e3 <- cross(e1, e2)
  e3 <- unit(e3)
  out <- rbind(e1, e2, e3)[order(order), , drop = FALSE]
  rownames(out) <- c("v1", "v2", "v3")
  out
}
