#' The attributes of a shape, as rgl reports them
#'
#' rgl's `rgl.attrib()`: the values of one attribute of a shape of the
#' current device, as a matrix with a row per value and rgl's columns:
#' `"vertices"` (x, y, z: the kept vertices of points, lines, faces,
#' surfaces and meshes, the centres of spheres and sprites, the anchors of
#' labels), `"normals"` (x, y, z per vertex of lit faces and surfaces),
#' `"colors"` (r, g, b, a, between 0 and 1: one per vertex or item, or a
#' single row when all are the same, as [material3d()]`(id = )` reports
#' them), `"texcoords"` (s, t per vertex of textured faces and surfaces),
#' `"dim"` (r, c: a surface's grid), `"texts"` (labels), `"adj"` (x, y, z:
#' a label set's or 3D sprites' adjustment, one row), `"cex"` (a label set's
#' size, 1 for 16 pixels), `"radii"` (r: spheres' radii, sprites' sides; one
#' row when all are the same), `"centers"` (x, y, z: each primitive's
#' centroid, the centres of spheres and sprites, the anchors of labels),
#' `"normals"` and `"offsets"` of planes and clip planes (one per plane, as
#' given), and of 3D sprites (`sprites3d(shapes = )`) `"ids"` (the shapes'
#' ids), `"types"`, `"usermatrix"` (rgl's layout) and `"pos"`. Unique
#' prefixes of the names work.
#'
#' `tests/testthat/test-attrib.R` compares every attribute of a scene of
#' every kind with rgl 1.0.1's. Where rglvtk keeps a shape differently the
#' values differ: `lines3d()` strips are kept as segments; meshes keep their
#' shared vertices, where rgl expands them to face corners; texture
#' coordinates are kept only for textured shapes; surfaces' normals average
#' their quads' normals; labels keep a TrueType file instead of `"family"`
#' and `"font"`, and `pos` as their `"adj"`; planes' `"vertices"` are not
#' kept. `"flags"`, `"fogscale"` and `"axes"` have no rows, and `"indices"`
#' none either (shapes drawn with `indices` keep their vertices shared). As
#' in rgl, an id that is no shape, or an attribute the shape does not have,
#' gives a count of 0 and a matrix without rows.
#'
#' `rgl.attrib.count()` is the number of rows; `rgl.attrib.info()` a data
#' frame with a row per shape and attribute (`id`, `attrib`, `nrow`,
#' `ncol`), by default only the attributes that have values.
#'
#' @param id A shape's id (for `rgl.attrib.info()`, several; by default
#'   every object of the current device).
#' @param attrib One attribute name (or a unique prefix), see Description.
#' @param first,last The rows to return.
#' @param attribs For `rgl.attrib.info()`: the attribute names to list
#'   (`NULL`: all).
#' @param showAll For `rgl.attrib.info()`: list attributes without values
#'   too.
#' @return `rgl.attrib()`: a numeric matrix (character for `"texts"`) with
#'   rgl's column names; `rgl.attrib.count()`: an integer;
#'   `rgl.attrib.info()`: a data frame.
#' @seealso [ids3d()], [material3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' ids <- plot3d(rnorm(100), rnorm(100), rnorm(100), type = "s", col = "red")
#' rgl.attrib(ids["data"], "vertices", last = 5)
#' rgl.attrib.count(ids["data"], "radii")
#' rgl.attrib.info(ids["data"])
#' close3d()
#' @export
rgl.attrib <- function(id, attrib, first = 1, last = rgl.attrib.count(id, attrib)) {
  attrib <- attrib_name(attrib)
  values <- shape_attrib(id, attrib)
  rows <- nrow(values)
  # The default, rgl's, would read the whole attribute a second time.
  if (missing(last)) last <- rows
  first <- check_count(first, "first", min = 1)
  last <- check_count(last, "last", min = 0)
  if (last < first) return(values[0, , drop = FALSE])
  if (last > rows) stop_arg("last", sprintf("is %d, but the attribute has %d rows", last, rows))
  values[first:last, , drop = FALSE]
}

#' @rdname rgl.attrib
#' @export
rgl.attrib.count <- function(id, attrib) {
  nrow(shape_attrib(id, attrib_name(attrib)))
}

#' @rdname rgl.attrib
#' @export
rgl.attrib.info <- function(id = ids3d("all", 0)$id, attribs = NULL, showAll = FALSE) {
  if (!is.numeric(id) || anyNA(id)) stop_arg("id", "must be object ids")
  attribs <- if (is.null(attribs)) names(rgl_attrib_columns) else
    vapply(attribs, attrib_name, "", USE.NAMES = FALSE)
  showAll <- check_flag(showAll, "showAll")
  rows <- lapply(id, function(one) {
    counts <- vapply(attribs, function(a) nrow(shape_attrib(one, a)), integer(1))
    keep <- showAll | counts > 0
    data.frame(id = rep(as.integer(one), sum(keep)), attrib = attribs[keep],
               nrow = unname(counts[keep]), ncol = unname(rgl_attrib_columns[attribs[keep]]),
               stringsAsFactors = FALSE)
  })
  out <- do.call(rbind, c(list(data.frame(id = integer(), attrib = character(),
                                          nrow = integer(), ncol = integer())), rows))
  rownames(out) <- NULL
  out
}

# rgl's attribute names and the column names of each.
rgl_attrib_column_names <- list(
  vertices = c("x", "y", "z"), normals = c("x", "y", "z"), colors = c("r", "g", "b", "a"),
  texcoords = c("s", "t"), dim = c("r", "c"), texts = "text", cex = "cex",
  adj = c("x", "y", "z"), radii = "r", centers = c("x", "y", "z"), ids = "id",
  usermatrix = c("x", "y", "z", "w"), types = "type", flags = "flag", offsets = "offset",
  family = "family", font = "font", pos = "pos", fogscale = "fogscale",
  axes = c("x", "y", "z"), indices = "vertex")
rgl_attrib_columns <- lengths(rgl_attrib_column_names)

attrib_name <- function(attrib) {
  if (!is.character(attrib) || length(attrib) != 1L || is.na(attrib)) {
    stop_arg("attrib", "must be one attribute name")
  }
  hit <- pmatch(attrib, names(rgl_attrib_columns))
  if (is.na(hit)) {
    stop_arg("attrib", sprintf("is '%s', which is not one of %s (or a unique prefix)", attrib,
                               paste(names(rgl_attrib_columns), collapse = ", ")))
  }
  names(rgl_attrib_columns)[hit]
}

# The attribute as a matrix with rgl's columns; no rows for an id that is no
# shape of the current device.
shape_attrib <- function(id, attrib) {
  id <- check_count(id, "id", min = 0)
  columns <- rgl_attrib_column_names[[attrib]]
  got <- if (rgl.cur() == 0) NULL else vtk_call(rglvtk_shape_attrib, id, attrib)
  if (!is.null(got$strings)) {
    values <- got$strings
    Encoding(values) <- "UTF-8"
  } else if (attrib %in% c("texts", "types", "family")) {
    values <- character()
  } else {
    values <- if (is.null(got)) numeric() else got$numbers
    # rgl's NA where an attribute has no value (adj's y and z with `pos`).
    values[is.nan(values)] <- NA_real_
  }
  matrix(values, ncol = length(columns), dimnames = list(NULL, columns))
}
