# Wireframes: the quad edges of a cube (no diagonals) and an icosahedron's triangles.
wire3d(cube3d(), lwd = 2)
wire3d(scale3d(icosahedron3d(), 0.6, 0.6, 0.6), color = "red")
