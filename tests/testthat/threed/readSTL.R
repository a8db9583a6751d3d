# Two binary STL files, written here and drawn by readSTL() with triangles3d(): a
# tetrahedron and a square pyramid beside it. (rgl 1.0.1 reads only binary STL; that
# ASCII files give the same triangles is checked in test-mesh-io.R.)
write_stl <- function(points, faces) {
  file <- tempfile(fileext = ".stl")
  con <- file(file, "wb")
  writeBin(raw(80), con)
  writeBin(length(faces), con, size = 4, endian = "little")
  for (k in faces) {
    writeBin(c(0, 0, 0, t(points[k, ])), con, size = 4, endian = "little")
    writeBin(0L, con, size = 2, endian = "little")
  }
  close(con)
  file
}
tetra <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0), c(0, 0, 1))
bin1 <- write_stl(tetra, list(c(1, 3, 2), c(1, 2, 4), c(2, 3, 4), c(3, 1, 4)))
pyramid <- rbind(c(1.5, 0, 0), c(2.5, 0, 0), c(2.5, 1, 0), c(1.5, 1, 0), c(2, 0.5, 1))
bin2 <- write_stl(pyramid, list(c(1, 3, 2), c(1, 4, 3), c(1, 2, 5), c(2, 3, 5), c(3, 4, 5),
                                c(4, 1, 5)))
# Material arguments pass on to triangles3d(). (Without specular = "black" the pyramid's
# face towards the light is pale cyan in rgl, near white in rglvtk: a lighting difference
# of triangles3d(), not of reading.)
readSTL(bin1, ascii = FALSE, col = "red", specular = "black")
readSTL(bin2, ascii = FALSE, col = "steelblue", specular = "black")
