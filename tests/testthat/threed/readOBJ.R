# An OBJ file with quads, triangles and per-vertex normals, written here and read by
# readOBJ(); its triangles and quads drawn (rgl 1.0.1's readOBJ and rglvtk's number the
# vertices differently, so the picture, not the numbers, is compared; the normals are
# compared in test-mesh-io.R, as rglvtk's triangles3d() takes no normals yet).
obj <- tempfile(fileext = ".obj")
writeLines(c("# a house",
             "v 0 0 0", "v 1 0 0", "v 1 1 0", "v 0 1 0",
             "v 0 0 1", "v 1 0 1", "v 1 1 1", "v 0 1 1", "v 0.5 0 1.6", "v 0.5 1 1.6",
             "vn -1 -1 -1", "vn 1 -1 -1", "vn 1 1 -1", "vn -1 1 -1",
             "vn -1 -1 0.3", "vn 1 -1 0.3", "vn 1 1 0.3", "vn -1 1 0.3", "vn 0 -1 1", "vn 0 1 1",
             "f 1//1 4//4 3//3 2//2", "f 1//1 2//2 6//6 5//5", "f 2//2 3//3 7//7 6//6",
             "f 3//3 4//4 8//8 7//7", "f 4//4 1//1 5//5 8//8",
             "f 5//5 6//6 9//9", "f 7//7 8//8 10//10",
             "f 6//6 7//7 10//10 9//9", "f 8//8 5//5 9//9 10//10"), obj)
m <- readOBJ(obj)
triangles3d(t(m$vb[1:3, m$it]), color = "tan")
quads3d(t(m$vb[1:3, m$ib]), color = "firebrick")
