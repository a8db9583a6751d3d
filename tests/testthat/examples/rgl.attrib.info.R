# The examples of rgl 1.0.1's help page rgl.attrib.info.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


open3d()
id <- points3d(rnorm(100), rnorm(100), rnorm(100), col = "green")
rgl.attrib.info(id, showAll = TRUE)
rgl.attrib.count(id, "vertices")

merge(rgl.attrib.info(), ids3d("all"))



