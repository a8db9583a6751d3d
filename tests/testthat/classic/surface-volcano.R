# After rgl 0.64-13 man/surface.Rd (the volcano example taken from persp) in its 0.92
# form with back = "lines": Maunga Whau as a height field coloured by terrain.colors.
# Exercises: rgl.clear(); rgl.surface(x, z, y) with y a matrix, one colour per vertex
# from a lookup table, back = "lines"; the default viewpoint and light.

y <- 2 * volcano              # exaggerate the relief
x <- 10 * (1:nrow(y))         # 10 metre spacing (south to north)
z <- 10 * (1:ncol(y))         # 10 metre spacing (east to west)
ylim <- range(y)
colorlut <- terrain.colors(ylim[2] - ylim[1] + 1)
col <- colorlut[y - ylim[1] + 1]
rgl.clear()
rgl.surface(x, z, y, color = col, back = "lines")
