# A cube mesh (quads over 8 shared vertices), lit face by face: it has no normals.
shade3d(cube3d(col = "green"))
