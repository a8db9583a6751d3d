# The examples of rgl 1.0.1's help page decorate3d.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


open3d()
shade3d(tetrahedron3d(), col = "red")
decorate3d(main = "A Tetrahedron")



