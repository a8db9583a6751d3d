# After rgl 0.64-13 demo/lsystem.r (Daniel Adler): a plant grown by an L-system and
# drawn by a 3D turtle, brown translucent stems and green leaves, each leaf a small
# sphere inside a glowing sprite. The grammar and turtle here are this script's own
# (a string rewriting system); the drawing calls are the demo's.
# Exercises: rgl.clear(), rgl.clear(type = "bbox"), rgl.clear(type = "light") (partial
# of "lights"); rgl.bg(color = "black"); rgl.light(); one rgl.lines call per stem
# segment with col =, size = 1.5, alpha = 0.5; rgl.spheres(color = "green");
# rgl.sprites with a greyscale texture used as alpha (textype = "alpha"), alpha = 0.5.

rotation <- function(axis, degrees) {
  a <- degrees * pi / 180
  c0 <- cos(a)
  s0 <- sin(a)
  switch(axis,
         x = matrix(c(1, 0, 0, 0, c0, s0, 0, -s0, c0), 3),
         y = matrix(c(c0, 0, -s0, 0, 1, 0, s0, 0, c0), 3),
         z = matrix(c(c0, s0, 0, -s0, c0, 0, 0, 0, 1), 3))
}

# One rewriting step: every "S" (stem) becomes the rule; other symbols stay.
grow <- function(word, rule, levels) {
  for (i in seq_len(levels)) word <- gsub("S", rule, word, fixed = TRUE)
  word
}

# The turtle reads the word: S moves 5 units drawing a stem, L draws a leaf, + and -
# pitch by 25 degrees, < and > turn about the stem by 120 degrees, [ and ] save and
# restore the turtle.
draw_plant <- function(word, level) {
  rgl.clear()
  rgl.clear(type = "bbox")
  rgl.clear(type = "light")
  rgl.bg(color = "black")
  rgl.light()
  turtle <- list(pos = c(0, 0, 0), frame = diag(3))
  stack <- list()
  for (symbol in strsplit(word, "")[[1]]) {
    if (symbol == "S") {
      to <- turtle$pos + 5 * turtle$frame[, 2]
      rgl.lines(c(turtle$pos[1], to[1]), c(turtle$pos[2], to[2]), c(turtle$pos[3], to[3]),
                col = "brown", size = 1.5, alpha = 0.5)
      turtle$pos <- to
    } else if (symbol == "L") {
      p <- turtle$pos
      rgl.spheres(p[1], p[2], p[3], radius = 0.1 + level * 0.3, color = "green")
      rgl.sprites(p[1], p[2], p[3], radius = 0.5 + level * 0.3, color = "green",
                  texture = file.path(texture_dir, "particle.png"), textype = "alpha",
                  alpha = 0.5)
    } else if (symbol %in% c("+", "-")) {
      turtle$frame <- turtle$frame %*% rotation("x", if (symbol == "+") 25 else -25)
    } else if (symbol %in% c("<", ">")) {
      turtle$frame <- turtle$frame %*% rotation("y", if (symbol == "<") 120 else -120)
    } else if (symbol == "[") {
      stack <- c(list(turtle), stack)
    } else if (symbol == "]") {
      turtle <- stack[[1]]
      stack <- stack[-1]
    }
  }
}

level <- 2
draw_plant(grow("S", "S[+SL]<[+SL]<[+SL]S", level), level)
