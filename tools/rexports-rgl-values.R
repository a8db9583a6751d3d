# Computes the values tests/testthat/test-mesh-tools.R, test-contours3d.R and
# test-arc3d.R compare with, by running rgl 1.0.1 (in its own process; never with
# rglvtk), for the rgl exports written over meshes and shapes (GramSchmidt,
# as.triangles3d, as.tmesh3d, getBoundary3d, clipMesh3d, contourLines3d,
# filledContour3d, arc3d): Rscript tools/rexports-rgl-values.R writes
# tests/testthat/ref/rexports-rgl.rds.
options(rgl.useNULL = TRUE)
suppressPackageStartupMessages(library(rgl))
strip <- function(m) { m <- unclass(m); m[c("vb", "it", "ib", "is", "ip", "normals", "texcoords", "material", "meshColor", "values")] }
source(file.path("tests", "testthat", "helper-mesh-sets.R"))
out <- list()
A <- matrix(c(2, 0, 0,  1, 1, 0,  1, 1, 1), 3, 3, byrow = TRUE)
out$gs <- GramSchmidt(A[1, ], A[2, ], A[3, ])
out$gs_order <- GramSchmidt(A[1, ], A[2, ], A[3, ], order = c(2, 1, 3))
out$gs_rank2 <- GramSchmidt(c(1, 0, 0), c(2, 0, 0), c(0, 1, 1))
out$tri_cube <- as.triangles3d(cube3d())
out$tri_cubo <- as.triangles3d(cuboctahedron3d())
out$tri_cube_normals <- as.triangles3d(addNormals(cube3d()), attribute = "normals")
cols <- cube3d(color = rainbow(8))
out$tri_cube_colors <- as.triangles3d(cols, attribute = "colors")
out$tmesh_cubo <- strip(as.tmesh3d(cuboctahedron3d()))
open_box <- cube3d(col = "blue")
open_box$ib <- open_box$ib[, -(1:2)]
out$boundary <- strip(getBoundary3d(open_box))
out$boundary_sorted <- strip(getBoundary3d(open_box, sorted = TRUE))
out$boundary_full <- strip(getBoundary3d(open_box, simplify = FALSE))
vecnorm <- function(vals) apply(vals, 1, function(row) sqrt(sum(row^2)))
clip1 <- clipMesh3d(cube3d(), fn = "z", bound = 0.25)
out$clip_z <- list(n = ncol(clip1$it), area = mesh_area(clip1), tris = triangle_set(clip1))
clip2 <- clipMesh3d(cube3d(), fn = vecnorm, bound = sqrt(2), greater = FALSE, minVertices = 200)
out$clip_ball <- list(n = ncol(clip2$it), area = mesh_area(clip2), tris = triangle_set(clip2))
clip3 <- clipMesh3d(icosahedron3d(), fn = function(x, y, z) x + 2 * y, bound = 0.3, keepValues = TRUE)
out$clip_values <- list(area = mesh_area(clip3), values = sort(round(clip3$values, 10)))
out$contour_cube <- contourLines3d(subdivision3d(cube3d(), deform = FALSE), plot = FALSE)
z <- volcano[seq(1, 87, by = 4), seq(1, 61, by = 4)]
vmesh <- grid_mesh(z)
out$contour_volcano <- contourLines3d(vmesh, plot = FALSE, nlevels = 5)
out$contour_two <- contourLines3d(icosahedron3d(), fn = list(a = "x", b = function(x, y, z) x + y),
                                  levels = c(-0.5, 0.5), plot = FALSE)
fc <- filledContour3d(vmesh, nlevels = 5, plot = FALSE)
out$filled_volcano <- list(levels = pretty(range(vmesh$vb[3, ]), 5),
                           col = sort(unique(fc$material$color)),
                           area = vapply(sort(unique(fc$material$color)), function(cl) {
                             # rgl colours the bands' vertices: a triangle by its first.
                             face_col <- fc$material$color[fc$it[1, ]]
                             sub <- fc; sub$it <- fc$it[, face_col == cl, drop = FALSE]; mesh_area(sub)
                           }, 1), total = mesh_area(vmesh))
unit <- function(v) v / sqrt(sum(v^2))
out$arc_quarter <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), plot = FALSE)
out$arc_n <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), n = 4, plot = FALSE)
out$arc_spiral <- arc3d(c(1, 0, 0), c(0, 0, 2), c(0, 0, 0), plot = FALSE)
out$arc_long <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), base = 1, plot = FALSE)
out$arc_loops <- arc3d(c(1, 0, 0), c(0, 2, 0), c(0, 0, 0), base = -1, n = 3, plot = FALSE)
out$arc_two <- arc3d(rbind(c(1, 0, 0), c(0, 0, 1)), unit(c(1, 1, 1)), c(0, 0, 0), plot = FALSE)
out$arc_centre <- arc3d(c(2, 1, 1), c(1, 2, 1), c(1, 1, 1), n = 5, plot = FALSE)
out$material_names <- rgl.material.names
out$material_readonly <- rgl.material.readonly
out$par3d_names <- rgl.par3d.names
out$par3d_readonly <- rgl.par3d.readonly
saveRDS(out, file.path("tests", "testthat", "ref", "rexports-rgl.rds"), version = 2)
cat("wrote", length(out), "values\n")
