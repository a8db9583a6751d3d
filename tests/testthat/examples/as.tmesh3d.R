# The examples of rgl 1.0.1's help page as.tmesh3d.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


x <- cuboctahedron3d()
x             # has quads and triangles
as.tmesh3d(x) # has only triangles



