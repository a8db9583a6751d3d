# The scene whose rgl.attrib() values test-attrib.R compares with rgl 1.0.1's
# (tools/attrib-rgl-values.R runs the same code under rgl and stores its
# answers in ref/attrib-rgl.rds). Plain R on the *3d API both packages share;
# it draws on the current device and returns the objects' ids by name.

attrib_names <- c("vertices", "normals", "colors", "texcoords", "dim", "texts", "cex", "adj",
                  "radii", "centers", "ids", "usermatrix", "types", "flags", "offsets",
                  "family", "font", "pos", "fogscale", "axes", "indices")

attrib_scene <- function() {
  ids <- list()
  ids$points <- points3d(1:4, c(2, 1, 4, 3), 0, col = c("red", "blue"))
  ids$lines <- lines3d(c(0, 1, 2), c(0, 1, 0), c(0, 0, 1), col = "green", lwd = 2)
  ids$segments <- segments3d(c(0, 1, 1, 2), c(0, 0, 1, 1), 0, col = c("red", "blue"))
  ids$triangles <- triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0),
                               normals = matrix(c(0, 0, 1), 3, 3, byrow = TRUE),
                               texcoords = matrix(c(0, 0, 1, 0, 0, 1), 3, 2, byrow = TRUE))
  ids$quads <- quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 1, alpha = 0.5)
  ids$mesh <- shade3d(cube3d(col = "orange"))
  ids$wire <- wire3d(tetrahedron3d(col = "black"))
  ids$surface <- surface3d(1:3, 1:2, matrix(c(1, 2, 4, 3, 5, 6), 3), col = "grey")
  ids$texts <- text3d(1:2, 0, 0, c("a", "bc"), adj = c(0, 1), cex = 2)
  ids$texts_pos <- text3d(0, 1, 0, "p", pos = 3, offset = 0.5)
  ids$spheres <- spheres3d(1:3, 0, 0, radius = c(0.2, 0.3, 0.4), col = "red")
  ids$sprites <- sprites3d(0, 0, 1:2, radius = 0.5, col = "blue")
  tet <- shade3d(tetrahedron3d(col = "purple"))
  ids$shape_sprites <- sprites3d(1:2, 0, 0, radius = 0.3, shapes = tet,
                                 userMatrix = rotationMatrix(pi / 4, 0, 0, 1))
  ids$planes <- planes3d(1, 1, 1, -3, col = "pink")
  ids$abclines <- abclines3d(0, 0, 0, 1, 0, 0)
  ids$clipplanes <- clipplanes3d(0, 0, -1, 10)
  ids
}

# rgl.attrib() of every attribute of every object in `ids`.
attrib_values <- function(ids) {
  lapply(ids, function(id) {
    stats::setNames(lapply(attrib_names, function(a) rgl.attrib(id, a)), attrib_names)
  })
}
