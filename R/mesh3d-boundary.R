#' The boundary of a mesh
#'
#' `getBoundary3d()` makes a mesh of the segments along the edges that
#' belong to only one triangle or quad of `mesh`: the border of an open
#' surface (a closed one has none). Each segment keeps the direction its
#' face goes round. `sorted = TRUE` orders the segments so that each starts
#' where the one before it ends, as far as the boundary allows (each closed
#' loop in turn). `simplify = TRUE` keeps only the vertices the segments
#' use, numbered in the order the segments meet them; `FALSE` keeps all of
#' `mesh`'s vertices.
#'
#' @param mesh A `mesh3d` object.
#' @param sorted Whether to order the segments along the boundary.
#' @param simplify Whether to drop the vertices the segments do not use.
#' @param ... Material properties of the result (as [material3d()] takes
#'   them).
#' @return A `mesh3d` object of segments (none for a closed mesh).
#' @seealso [mesh3d()], [clipMesh3d()]
#' @examples
#' x <- cube3d(col = "blue")
#' x$ib <- x$ib[, -(1:2)]     # an open box
#' b <- getBoundary3d(x, sorted = TRUE, col = "black")
#' b
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(x, alpha = 0.2)
#' shade3d(b, lwd = 3)
#' c(b$is[1, 1], b$is[2, ])  # the boundary's vertices in sequence
#' close3d()
#' @export
getBoundary3d <- function(mesh, sorted = FALSE, simplify = TRUE, ...) {
  check_mesh(mesh, "mesh")
  check_flag(sorted, "sorted")
  check_flag(simplify, "simplify")
  material <- list(...)
  if (length(material) && (is.null(names(material)) || any(!nzchar(names(material))))) {
    stop_arg("...", "must be named material properties")
  }
  edges <- mesh_edges(mesh)
  if (ncol(edges)) {
    key <- pmin(edges[1, ], edges[2, ]) * (ncol(mesh$vb) + 1) + pmax(edges[1, ], edges[2, ])
    once <- !(duplicated(key) | duplicated(key, fromLast = TRUE))
    edges <- edges[, once, drop = FALSE]
    if (sorted && ncol(edges) > 1L) edges <- edges[, chain_edges(edges), drop = FALSE]
  }
  # Checked here, so that a bad material is an error now, not when drawn.
  if (length(material)) {
    merge_material3d(material3d_defaults(), material)
    material <- fix_material_names(material)
  }
  result <- mesh3d(vertices = mesh$vb, segments = if (ncol(edges)) edges,
                   material = material)
  if (!ncol(edges)) result$is <- matrix(integer(), nrow = 2)
  if (simplify) result <- drop_unused_vertices(result)
  result
}

# Each face's edges, corner to next corner: a 2-row matrix.
mesh_edges <- function(mesh) {
  edges <- matrix(integer(), nrow = 2)
  for (faces in list(mesh$it, mesh$ib)) {
    if (!length(faces)) next
    per <- nrow(faces)
    edges <- cbind(edges, rbind(as.vector(faces), as.vector(faces[c(2:per, 1L), , drop = FALSE])))
  }
  storage.mode(edges) <- "integer"
  edges
}

# An order of the edges that follows each from the one ending where it
# starts; when none does, the first edge not yet used starts the next run.
chain_edges <- function(edges) {
  n <- ncol(edges)
  used <- logical(n)
  starting <- split(seq_len(n), edges[1, ])
  out <- integer(n)
  current <- 1L
  for (k in seq_len(n)) {
    out[k] <- current
    used[current] <- TRUE
    if (k == n) break
    nxt <- starting[[as.character(edges[2, current])]]
    nxt <- nxt[!used[nxt]]
    current <- if (length(nxt)) nxt[1] else which(!used)[1]
  }
  out
}

# The mesh with only the vertices its points, segments and faces use,
# numbered in the order they are first used; per-vertex normals, texture
# coordinates, colours and values follow.
drop_unused_vertices <- function(mesh) {
  n <- ncol(mesh$vb)
  used <- unique(as.integer(c(mesh$ip, mesh$is, mesh$it, mesh$ib)))
  renumber <- integer(n)
  renumber[used] <- seq_along(used)
  for (part in c("ip", "is", "it", "ib")) {
    idx <- mesh[[part]]
    if (is.null(idx)) next
    mesh[[part]] <- if (is.matrix(idx)) matrix(renumber[idx], nrow = nrow(idx)) else renumber[idx]
  }
  mesh$vb <- mesh$vb[, used, drop = FALSE]
  if (!is.null(mesh$normals)) mesh$normals <- mesh$normals[, used, drop = FALSE]
  if (!is.null(mesh$texcoords)) mesh$texcoords <- mesh$texcoords[, used, drop = FALSE]
  if (identical(mesh$meshColor, "vertices")) {
    for (prop in c("color", "alpha")) {
      if (length(mesh$material[[prop]]) == n && n > 1L) {
        mesh$material[[prop]] <- mesh$material[[prop]][used]
      }
    }
  }
  if (length(mesh$values) == n) mesh$values <- mesh$values[used]
  mesh
}
