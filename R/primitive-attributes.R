# rgl's `normals`, `texcoords` and `indices` of the primitive functions
# (rgl 1.0.1's ?primitives; classic RGL's rgl.triangles/rgl.quads took
# normals and texcoords): a normal and texture coordinates per vertex of
# triangles and quads, and vertices used again through `indices`, as in a
# mesh3d. Faces with any of them are drawn by the mesh path
# (rglvtk_mesh_add); points and segments with `indices` are expanded.

primitive_attribute_names <- c("normals", "texcoords", "indices")

# The attributes among a call's `...`, and the rest (the material).
split_primitive_attributes <- function(dots) {
  named <- names(dots)
  if (is.null(named)) named <- rep("", length(dots))
  is_attr <- named %in% primitive_attribute_names
  list(attributes = dots[is_attr], material = dots[!is_attr])
}

# Vertex numbers of `indices` (1-based) among `n` vertices, checked.
check_indices <- function(indices, n) {
  if (!is.numeric(indices) || !length(indices) || anyNA(indices) ||
      any(indices != round(indices)) || min(indices) < 1 || max(indices) > n) {
    stop_arg("indices", sprintf("must be vertex numbers from 1 to %d", n))
  }
  as.integer(indices)
}

# One row per vertex of `n`: xyz.coords()/xy.coords() of the argument, as rgl
# takes them, as a (columns x n) matrix.
vertex_rows <- function(value, name, n, columns) {
  coords <- tryCatch(
    suppressWarnings(if (columns == 3L) grDevices::xyz.coords(value) else grDevices::xy.coords(value)),
    error = function(e) stop_arg(name, sprintf("must be coordinates: %s", conditionMessage(e))))
  m <- rbind(coords$x, coords$y, if (columns == 3L) coords$z)
  if (ncol(m) != n) {
    stop_arg(name, sprintf("has %d rows, but there are %d vertices (one row per vertex)",
                           ncol(m), n))
  }
  if (any(!is.finite(m))) stop_arg(name, "must be finite")
  storage.mode(m) <- "double"
  m
}

# `normals` and `texcoords` belong to faces: an error naming the first given
# to `fn`, which draws something else.
refuse_face_attributes <- function(attrs, fn) {
  for (a in c("normals", "texcoords")) {
    if (!is.null(attrs[[a]])) {
      stop_arg(a, sprintf("is for the faces of triangles3d() and quads3d(), not %s", fn))
    }
  }
}

# Draws `kind` ("points", "lines", "triangles" or "quads") at the vertices
# `xyz` with the attributes `attrs` and the checked `material`; `fn` names
# the caller in errors. Every check comes before the shape is drawn.
add_with_attributes <- function(kind, fn, xyz, attrs, material) {
  n <- length(xyz$x)
  per <- c(points = 1L, lines = 2L, triangles = 3L, quads = 4L)[[kind]]
  idx <- if (is.null(attrs$indices)) seq_len(n) else check_indices(attrs$indices, n)
  if (length(idx) %% per != 0L) {
    given <- if (is.null(attrs$indices)) "'x', 'y' and 'z' have" else "'indices' has"
    stop(sprintf("%s needs a multiple of %d vertices, but %s %d", fn, per, given, length(idx)),
         call. = FALSE)
  }
  if (!kind %in% c("triangles", "quads")) {
    refuse_face_attributes(attrs, fn)
    cols <- spread_colors(material, idx, "vertices", n)
    return(vtk_call(rglvtk_shape_add, kind, xyz$x[idx], xyz$y[idx], xyz$z[idx], cols$color,
                    cols$alpha, material))
  }
  normals <- if (!is.null(attrs$normals)) vertex_rows(attrs$normals, "normals", n, 3L)
  texcoords <- if (!is.null(attrs$texcoords)) vertex_rows(attrs$texcoords, "texcoords", n, 2L)
  vb <- rbind(xyz$x, xyz$y, xyz$z, 1)
  storage.mode(vb) <- "double"
  vtk_call(rglvtk_mesh_add, kind, vb, matrix(idx, nrow = per), normals, texcoords, "vertices",
           material$color, material$alpha, material)
}
