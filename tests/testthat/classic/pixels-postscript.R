# After rgl 0.7x man/rgl.pixels.Rd and man/postscript.Rd: the volcano surface is read
# back with rgl.pixels (colour and depth) and written as EPS with rgl.postscript; a
# quad under the surface then shows the mean colour of the covered pixels, and its
# width the covered share of the window.
# Exercises: rgl.clear(); rgl.bg(color = "white"); rgl.surface; rgl.pixels(component =
# c("red", "green", "blue")) and rgl.pixels(component = "depth"); rgl.postscript(file,
# fmt = "eps"); rgl.quads(lit = FALSE) with a colour computed from the pixels.

rgl.clear()
rgl.bg(color = "white")
y <- 2 * volcano
x <- 10 * (1:nrow(y))
z <- 10 * (1:ncol(y))
rgl.surface(x, z, y, color = "#c08040")
colour <- rgl.pixels(component = c("red", "green", "blue"))
depth <- rgl.pixels(component = "depth")
covered <- depth < 1
stopifnot(length(dim(colour)) == 3, dim(colour)[3] == 3, any(covered), !all(covered))
mean_rgb <- apply(colour, 3, function(channel) mean(channel[covered]))
eps <- file.path(tempdir(), "classic-volcano.eps")
rgl.postscript(eps, fmt = "eps")
stopifnot(file.exists(eps), file.info(eps)$size > 1000)
unlink(eps)
width <- diff(range(x)) * mean(covered)
rgl.quads(mean(x) + c(-1, 1, 1, -1) * width / 2, rep(min(y) - 40, 4),
          c(min(z), min(z), max(z), max(z)), color = rgb(mean_rgb[1], mean_rgb[2], mean_rgb[3]),
          lit = FALSE)
