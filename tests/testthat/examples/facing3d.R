# The examples of rgl 1.0.1's help page facing3d.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


open3d()
d <- rnorm(3)
d <- d/sqrt(sum(d^2))
shade3d( facing3d( icosahedron3d(), up = d, strict = FALSE), 
         col = "yellow")
wire3d( facing3d( icosahedron3d(), up = d, front = FALSE), 
         col = "black")
# Show the direction:
arrow3d(-2*d , -d)



