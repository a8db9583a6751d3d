# The examples of rgl 1.0.1's help page attributes.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


p <- plot3d(rnorm(100), rnorm(100), rnorm(100), type = "s", col = "red")
rgl.attrib(p["data"], "vertices", last = 10)



