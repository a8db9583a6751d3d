# Scenes whose geometry goes to the GL straight from the model (vtk/DirectMapper):
# each one must draw what VTK's generic polygon mapper draws of it
# (RGLVTK_DIRECT_UPLOAD=0); test-direct-upload.R compares pixel by pixel.
direct_scenes <- list(
  points_1e6 = function() {
    set.seed(11)
    n <- 1e6
    rgl.points(rnorm(n), rnorm(n), rnorm(n), color = rainbow(64)[1 + (seq_len(n) %% 64)])
  },
  surface_500 = function() {
    g <- seq(-3, 3, length.out = 500)
    y <- outer(g, g, function(a, b) sin(a) * cos(b) + 0.1 * a * b)
    rgl.surface(g, g, y, color = terrain.colors(32)[cut(y, 32)])
  },
  surface_translucent = function() {
    g <- seq(-3, 3, length.out = 60)
    y <- outer(g, g, function(a, b) sin(a) * cos(b))
    rgl.surface(g, g, y, color = "#3366cc", alpha = 0.5)
  },
  surface_wire_points = function() {
    g <- seq(-2, 2, length.out = 25)
    y <- outer(g, g, function(a, b) exp(-(a^2 + b^2) / 2))
    rgl.surface(g, g, y, color = "orange", front = "line", back = "point", size = 2)
  },
  surface_holes_textured = function() {
    g <- seq(-2, 2, length.out = 40)
    y <- outer(g, g, function(a, b) cos(a) * sin(b))
    y[10:14, 20:25] <- NA
    rgl.surface(g, g, y, color = "white",
                texture = system.file("textures", "particle.png", package = "rglvtk"))
  },
  lines_quads = function() {
    set.seed(5)
    rgl.lines(rnorm(400), rnorm(400), rnorm(400), color = heat.colors(400), size = 2)
    x <- c(-1, 1, 1, -1); y <- c(-1, -1, 1, 1)
    rgl.quads(x, y, rep(-1.5, 4), color = "grey70", lit = FALSE)
  },
  huge_offset = function() {
    s <- seq(0, 0.01, length.out = 11)
    o <- 1e9
    rgl.points(o + s, o + rev(s), o + 0 * s, color = "white", size = 5, lit = FALSE)
    rgl.lines(o + c(0, 0.01), o + c(0.005, 0.005), o + c(0, 0), color = "red", size = 2)
  }
)

# Renders one scene at 256 x 256 and returns the PNG's path.
render_direct_scene <- function(name, file) {
  rgl.open(width = 256, height = 256, offscreen = TRUE)
  on.exit(rgl.close())
  rgl.viewpoint(theta = 25, phi = 30)
  rgl.bg(color = "black")
  rgl.light(theta = 0, phi = 0)
  direct_scenes[[name]]()
  rgl.snapshot(file)
  file
}
