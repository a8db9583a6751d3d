# Makes rgl 1.0.1's files of the scene in test-export.R (run in its own process,
# never with rglvtk loaded): Rscript tests/testthat/ref/export/make-rgl-references.R
options(rgl.useNULL = TRUE); library(rgl)
open3d()
triangles3d(c(0, 1, 0, 2, 3, 2), c(0, 0, 1, 0, 0, 1), c(0, 0, 0, 1, 1, 1), color = "red")
quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), c(2, 2, 2, 2), color = "blue")
surface3d(1:4, 1:3, matrix(c(1, 2, 1, 2, 3, 2, 1, 2, 1, 0, 1, 0), 4, 3), color = "orange")
out <- "tests/testthat/ref/export"
writeSTL(file.path(out, "rgl-mesh.stl"), ascii = TRUE)
writePLY(file.path(out, "rgl-mesh.ply"), format = "ascii")
# Stored as .txt: R CMD check takes any .obj file for an object file.
writeOBJ(file.path(out, "rgl-mesh.obj"))
file.rename(file.path(out, "rgl-mesh.obj"), file.path(out, "rgl-mesh-obj.txt"))
