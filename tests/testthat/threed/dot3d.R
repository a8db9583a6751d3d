# The vertices of a subdivided octahedron, and of a cube, as points.
dot3d(subdivision3d(octahedron3d(), depth = 2), size = 5, color = "blue")
dot3d(cube3d(), size = 8, color = "red")
