# Subdivided tetrahedra: faceted without normals, smooth with addNormals().
y <- subdivision3d(tetrahedron3d(col = "red"), depth = 3)
shade3d(y)
shade3d(translate3d(addNormals(y), 2.2, 0, 0))
shade3d(translate3d(subdivision3d(cube3d(), depth = 3), 1.1, 2.2, 0), color = "orange", alpha = 0.5)
