# meshColor: one colour per face, per vertex (interpolated) and per corner ("legacy").
shade3d(translate3d(cuboctahedron3d(), -2.5, 0, 0), col = rainbow(14), meshColor = "faces")
shade3d(translate3d(cube3d(), 0, 0, 0),
        col = c("red", "green", "blue", "yellow", "cyan", "magenta", "white", "black"),
        meshColor = "vertices")
shade3d(translate3d(tetrahedron3d(), 2.5, 0, 0), col = c("red", "blue", "orange"),
        meshColor = "legacy")
