# rgl's example: all of the Platonic solids in a row.
shade3d(translate3d(tetrahedron3d(col = "red"), 0, 0, 0))
shade3d(translate3d(cube3d(col = "green"), 3, 0, 0))
shade3d(translate3d(octahedron3d(col = "blue"), 6, 0, 0))
shade3d(translate3d(dodecahedron3d(col = "cyan"), 9, 0, 0))
shade3d(translate3d(icosahedron3d(col = "magenta"), 12, 0, 0))
