# Thesis section 6.2.4: image generation for animation -- the round flight
# with a snapshot after every frame, then (where ImageMagick or ffmpeg is
# installed) an animated GIF of the frames.
# Usage: Rscript animation.R [output-directory] [frames]
library(rglvtk)
args <- commandArgs(trailingOnly = TRUE)
dir <- if (length(args) >= 1) args[1] else "animation"
frames <- if (length(args) >= 2) as.integer(args[2]) else 360L
dir.create(dir, showWarnings = FALSE, recursive = TRUE)

if (rgl.cur() == 0) rgl.open(width = 320, height = 240)
example(rgl.surface, package = "rglvtk", echo = FALSE)
progress <- utils::txtProgressBar(max = frames, style = 3)
started <- Sys.time()
for (i in seq_len(frames)) {
  rgl.viewpoint(i * 360 / frames, i * (60 / frames), interactive = FALSE)
  rgl.snapshot(file.path(dir, sprintf("frame%03d.png", i)))
  utils::setTxtProgressBar(progress, i)
}
close(progress)
seconds <- as.numeric(difftime(Sys.time(), started, units = "secs"))
cat(sprintf("%d frames in %.1f s (%.1f ms per frame)\n", frames, seconds, 1000 * seconds / frames))

gif <- file.path(dir, "flight.gif")
pngs <- file.path(dir, sprintf("frame%03d.png", seq_len(frames)))
if (nzchar(Sys.which("convert"))) {
  status <- system2("convert", c("-delay", "4", "-loop", "0", shQuote(pngs), shQuote(gif)))
} else if (nzchar(Sys.which("ffmpeg"))) {
  status <- system2("ffmpeg", c("-y", "-loglevel", "error", "-framerate", "25", "-i",
                                shQuote(file.path(dir, "frame%03d.png")), shQuote(gif)))
} else {
  status <- NA
  message("neither ImageMagick (convert) nor ffmpeg is installed: frames only")
}
if (isTRUE(status == 0)) cat("wrote", gif, "\n")
