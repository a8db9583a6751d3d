# A point light fixed in the scene (light3d(x, y, z, viewpoint.rel = FALSE)) just above
# a finely subdivided floor, diffuse only: the floor is brightest under the lamp and
# darkens away from it, which no directional light does. (rgl 1.0.1 lights per vertex,
# rglvtk per pixel: on a 60 x 60 grid both show the same gradient.)
clear3d("lights")
x <- seq(-1, 1, length.out = 61)
surface3d(x, x, matrix(0, 61, 61), color = "white", specular = "black")
light3d(x = 0.4, y = 0.3, z = 0.35, viewpoint.rel = FALSE, diffuse = "gold")
light3d(x = -0.5, y = -0.4, z = 0.5, viewpoint.rel = FALSE, diffuse = "steelblue",
        ambient = "black")
