# Scene files: OBJ, PLY, STL (rgl's writers), glTF and VTK XML. The bytes
# are made in C++ (src/export) from the model's drawn geometry, the same
# triangles the device draws; R checks the arguments and writes the bytes to
# the file or connection.

#' Write the scene as an OBJ, PLY or STL mesh file
#'
#' rgl's mesh writers: the shapes of the current subscene (and of its
#' children) as they are drawn -- spheres as their meshes, surfaces, quads
#' split into triangles -- go to a file that Blender, MeshLab, ParaView and 3D
#' printers read. Points and lines become small icosahedra (`pointShape`) and
#' cylinders unless kept as points and lines; texts and the bbox are not
#' written (these formats hold no text).
#'
#' OBJ holds no colours (as rgl's writer); PLY holds per-vertex colours with
#' alpha and combines every shape into one object (the format holds one); STL
#' holds triangles only, with their face normals.
#'
#' @param con A file name or a connection (opened in binary mode when it is
#'   not open; an open text-mode connection takes the ASCII formats).
#' @param pointRadius,lineRadius The radius of points and lines relative to
#'   the scene's scale (the geometric mean of its extents), when they are
#'   written as polyhedra.
#' @param pointShape The mesh (a `mesh3d`-like list with `vb` and `it`) put
#'   at each point, scaled by the radius; the default is an icosahedron of
#'   radius 1, what rgl's `icosahedron3d()` makes.
#' @param lineSides Lines are written as cylinders with this many sides.
#' @param pointsAsPoints,linesAsLines (OBJ) Whether points and lines stay
#'   "p" and "l" records.
#' @param pointsAsEdges,linesAsEdges (PLY) Whether points and lines stay
#'   "edge" records (a point as an edge from a vertex to itself).
#' @param withNormals Whether to write vertex normals.
#' @param withTextures (OBJ) Whether to write texture coordinates.
#' @param separateObjects (OBJ) Whether each shape is an object ("o") of its
#'   own, named by its type and id.
#' @param withColors (PLY) Whether to write vertex colours (RGBA).
#' @param format (PLY) Binary little- or big-endian, or ASCII.
#' @param ascii (STL) ASCII instead of binary STL.
#' @param ids The shapes to write (from [ids3d()]); `NULL`: all of them.
#' @param tags Not supported: rglvtk's objects carry no tags.
#' @return `con`, invisibly.
#' @seealso [writeGLTF()], [writeVTK()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(0, 0, 0, radius = 1, color = "red")
#' points3d(c(2, 3), c(0, 0), c(0, 1))
#' f <- tempfile(fileext = ".obj")
#' writeOBJ(f)
#' head(readLines(f), 3)
#' writePLY(tempfile(fileext = ".ply"), format = "ascii")
#' writeSTL(tempfile(fileext = ".stl"))
#' close3d()
#' @export
writeOBJ <- function(con, pointRadius = 0.005, pointShape = icosahedron_shape(),
                     lineRadius = pointRadius, lineSides = 20, pointsAsPoints = FALSE,
                     linesAsLines = FALSE, withNormals = TRUE, withTextures = TRUE,
                     separateObjects = TRUE, ids = NULL, tags = NULL) {
  options <- mesh_options(pointRadius, pointShape, lineRadius, lineSides,
                          check_flag(pointsAsPoints, "pointsAsPoints"),
                          check_flag(linesAsLines, "linesAsLines"),
                          withNormals = check_flag(withNormals, "withNormals"),
                          withTextures = check_flag(withTextures, "withTextures"),
                          separateObjects = check_flag(separateObjects, "separateObjects"))
  write_mesh("obj", con, options, ids, tags, text = TRUE)
}

#' @rdname writeOBJ
#' @export
writePLY <- function(con, format = c("little_endian", "big_endian", "ascii"),
                     pointRadius = 0.005, pointShape = icosahedron_shape(),
                     lineRadius = pointRadius, lineSides = 20, pointsAsEdges = FALSE,
                     linesAsEdges = pointsAsEdges, withColors = TRUE,
                     withNormals = !(pointsAsEdges || linesAsEdges), ids = NULL, tags = NULL) {
  format <- if (missing(format)) "little_endian" else
    check_choice(format, "format", c("little_endian", "big_endian", "ascii"))
  options <- mesh_options(pointRadius, pointShape, lineRadius, lineSides,
                          check_flag(pointsAsEdges, "pointsAsEdges"),
                          check_flag(linesAsEdges, "linesAsEdges"),
                          withNormals = check_flag(withNormals, "withNormals"),
                          withColors = check_flag(withColors, "withColors"), plyFormat = format)
  write_mesh("ply", con, options, ids, tags, text = format == "ascii")
}

#' @rdname writeOBJ
#' @export
writeSTL <- function(con, ascii = FALSE, pointRadius = 0.005, pointShape = icosahedron_shape(),
                     lineRadius = pointRadius, lineSides = 20, ids = NULL, tags = NULL) {
  check_flag(ascii, "ascii")
  options <- mesh_options(pointRadius, pointShape, lineRadius, lineSides, FALSE, FALSE,
                          ascii = ascii)
  write_mesh("stl", con, options, ids, tags, text = ascii)
}

#' Write the scene as glTF 2.0
#'
#' Writes the current subscene as a glTF 2.0 file (`.gltf`, text with the
#' data embedded) or its binary form (`.glb`), which Blender, three.js,
#' Babylon.js, VTK, ParaView and most 3D tools read: every shape as drawn
#' (spheres as meshes, surfaces, points, lines and texts' anchors), with its
#' colours per vertex and alpha, normals, texture and texture coordinates,
#' and a material made from its [material3d()] properties (metallic 0,
#' roughness from `shininess`, `emission`, blending when translucent, unlit
#' when `lit = FALSE`, one-sided when the back is culled); the camera as the
#' window frames the scene; the lights as directional lights
#' (`KHR_lights_punctual`), those that move with the viewer attached to the
#' camera. Labels, the background colour and the bbox go into the file's
#' `extras`, which rglvtk's web viewer ([rglvtkWidget()]) reads and other
#' readers ignore; so does each shape's node its id, type and (when it has
#' one) its [tag][tagged3d()].
#'
#' @param filename The file; `.glb` gives the binary container, anything
#'   else text glTF.
#' @param ids The shapes to write (from [ids3d()]); `NULL`: all of them.
#' @param binary Whether to write the binary container.
#' @return `filename`, invisibly.
#' @seealso [writeOBJ()], [writeVTK()], [rglvtkWidget()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(0, 0, 0, radius = 1, color = "steelblue", alpha = 0.5)
#' f <- tempfile(fileext = ".glb")
#' writeGLTF(f)
#' readBin(f, "raw", 4)  # "glTF"
#' close3d()
#' @export
writeGLTF <- function(filename, ids = NULL, binary = grepl("\\.glb$", filename, ignore.case = TRUE)) {
  filename <- check_string(filename, "filename")
  check_flag(binary, "binary")
  ids <- export_ids(ids, NULL)
  ensure_device3d()
  bytes <- vtk_call(rglvtk_export_gltf, ids, 0L, binary)
  write_bytes(bytes, path.expand(filename), "filename", text = !binary, what = "the glTF file")
  invisible(filename)
}

#' Write the scene as VTK XML for ParaView and PyVista
#'
#' Writes the current subscene's shapes, as drawn, in VTK's XML formats:
#' `.vtm` (a multiblock file with one `.vtp` block per shape, named by type
#' and id, in a directory VTK makes next to it) or `.vtp` (every shape in
#' one polydata). ParaView, PyVista (`pyvista.read()`) and `pvserver`, which
#' renders data too large for one machine in parallel, open them. Points
#' carry their colours as `RGBA` (the active scalars: ParaView shows them
#' with "Map Scalars" off), `Normals` and `TCoords`; cells a `shape_id`. In
#' a `.vtm` file, the block of a shape with a [tag][tagged3d()] carries it as
#' the field data string `tag`.
#'
#' @param filename A file name ending in `.vtm` or `.vtp`.
#' @param ids The shapes to write (from [ids3d()]); `NULL`: all of them.
#' @return `filename`, invisibly.
#' @seealso [writeGLTF()], [writeOBJ()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(1:3, 0, 0, radius = 0.4, color = rainbow(3))
#' f <- tempfile(fileext = ".vtm")
#' writeVTK(f)
#' file.exists(f)
#' close3d()
#' @export
writeVTK <- function(filename, ids = NULL) {
  filename <- check_string(filename, "filename")
  if (!grepl("\\.(vtm|vtp)$", filename, ignore.case = TRUE)) {
    stop_arg("filename", "must end in \".vtm\" or \".vtp\"")
  }
  ids <- export_ids(ids, NULL)
  ensure_device3d()
  path <- path.expand(filename)
  dir <- dirname(path)
  if (!dir.exists(dir)) stop_arg("filename", sprintf("names a directory that does not exist: '%s'", dir))
  # VTK picks the writer by the lower-case extension.
  vtk_call(rglvtk_export_vtk, sub("\\.(vtm|vtp)$", ".\\L\\1", path, perl = TRUE, ignore.case = TRUE),
           ids)
  invisible(filename)
}

# --- helpers -------------------------------------------------------------------

# An icosahedron with its vertices on the unit sphere, as rgl's
# icosahedron3d() makes (the default point shape).
icosahedron_shape <- function() {
  t <- (1 + sqrt(5)) / 2
  v <- matrix(c(-1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t,
                0, -1, -t, 0, 1, -t, t, 0, -1, t, 0, 1, -t, 0, -1, -t, 0, 1), nrow = 3)
  v <- v / sqrt(1 + t^2)
  it <- matrix(c(0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2,
                 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4,
                 11, 6, 2, 10, 8, 6, 7, 9, 8, 1), nrow = 3) + 1
  structure(list(vb = rbind(v, 1), it = it), class = c("mesh3d", "shape3d"))
}

# A point shape as xyz and 0-based triangle indices, its quads (ib) split.
check_point_shape <- function(shape) {
  bad <- function() stop_arg("pointShape", "must be a mesh (a list with 'vb' and 'it' or 'ib')")
  if (!is.list(shape) || !is.numeric(shape$vb) || !is.matrix(shape$vb) ||
      !nrow(shape$vb) %in% 3:4 || ncol(shape$vb) == 0L) bad()
  vb <- shape$vb
  xyz <- if (nrow(vb) == 4L) sweep(vb[1:3, , drop = FALSE], 2, vb[4, ], "/") else vb
  if (any(!is.finite(xyz))) stop_arg("pointShape", "must have finite vertices")
  tri <- integer(0)
  if (!is.null(shape$it)) tri <- c(tri, as.integer(shape$it))
  if (!is.null(shape$ib)) {
    ib <- matrix(as.integer(shape$ib), nrow = 4)
    tri <- c(tri, as.integer(rbind(ib[1, ], ib[2, ], ib[3, ], ib[1, ], ib[3, ], ib[4, ])))
  }
  if (!length(tri) || anyNA(tri) || any(tri < 1L) || any(tri > ncol(xyz))) {
    stop_arg("pointShape", "must have triangles (it) or quads (ib) indexing its vertices")
  }
  list(xyz = as.double(xyz), triangles = tri - 1L)
}

mesh_options <- function(pointRadius, pointShape, lineRadius, lineSides, pointsAsPoints,
                         linesAsLines, withNormals = TRUE, withTextures = FALSE,
                         separateObjects = FALSE, withColors = FALSE,
                         plyFormat = "little_endian", ascii = FALSE) {
  shape <- check_point_shape(pointShape)
  list(pointRadius = check_number(pointRadius, "pointRadius", 0),
       lineRadius = check_number(lineRadius, "lineRadius", 0),
       lineSides = check_count(lineSides, "lineSides", 3, 1000),
       pointShapeXyz = shape$xyz, pointShapeTriangles = shape$triangles,
       pointsAsPoints = pointsAsPoints, linesAsLines = linesAsLines,
       withNormals = withNormals, withTextures = withTextures,
       separateObjects = separateObjects, withColors = withColors,
       plyFormat = plyFormat, ascii = ascii)
}

export_ids <- function(ids, tags) {
  if (!is.null(tags)) {
    if (!is.null(ids)) stop_arg("tags", "cannot be given with 'ids': give one of them")
    if (!is.character(tags) || anyNA(tags)) stop_arg("tags", "must be tags (strings)")
    ensure_device3d()
    ids <- tagged3d(tags)
    if (!length(ids)) stop_arg("tags", "match no object in the scene")
  }
  if (is.null(ids)) return(integer(0))
  if (!length(ids)) stop_arg("ids", "must name at least one object (NULL: all)")
  check_object_ids(ids)
}

write_mesh <- function(format, con, options, ids, tags, text) {
  check_con(con)
  ids <- export_ids(ids, tags)
  ensure_device3d()
  bytes <- vtk_call(rglvtk_export_mesh, format, ids, options)
  write_bytes(bytes, con, "con", text, what = sprintf("the %s file", toupper(format)))
  invisible(con)
}

check_con <- function(con) {
  if (inherits(con, "connection")) return(invisible(con))
  check_string(con, "con")
}

# Writes `bytes` to a file name or a connection. A file is written whole,
# with the snapshots' care (src/device/WholeFile.h): a failed or killed write
# leaves nothing behind, a symbolic link is followed, a file keeps its mode
# and its hard links, a FIFO is written into (an error at once when nothing
# reads it) and never replaced.
write_bytes <- function(bytes, con, name, text, what) {
  if (inherits(con, "connection")) {
    if (!isOpen(con)) {
      open(con, "wb")
      on.exit(close(con))
    }
    if (summary(con)$text == "text") {
      if (!text) stop_arg(name, "is a text-mode connection: binary formats need a binary one")
      writeLines(rawToChar(bytes), con, sep = "")
    } else {
      writeBin(bytes, con)
    }
    return(invisible(con))
  }
  vtk_call(rglvtk_write_file, path.expand(con), bytes, what, name)
  invisible(con)
}
