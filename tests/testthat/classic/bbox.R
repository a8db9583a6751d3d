# After rgl 0.64-13 man/bbox.Rd and its 0.92 form: 100 normal points inside a bounding
# box decoration in a dark blue, glowing, translucent material, labels in white.
# Exercises: rgl.clear(); rgl.points with no material arguments (the default material:
# white, lit); rgl.bbox(color = c("#333377", "white"), emission = "#333377", specular =
# "#3333FF", shininess = 5, alpha = 0.8) with its default tick marks and labels.

set.seed(1)
rgl.clear()
rgl.points(rnorm(100), rnorm(100), rnorm(100))
rgl.bbox(color = c("#333377", "white"), emission = "#333377", specular = "#3333FF",
         shininess = 5, alpha = 0.8)
