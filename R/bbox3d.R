#' Set up the bounding-box decoration, the rgl 1.x way
#'
#' rgl 1.x's `bbox3d()`: the decoration [rgl.bbox()] draws, with rgl 1.x's
#' rules and defaults. Ticks sit at [pretty()] values by default (`xunit =
#' "pretty"`, about `xlen` of them, labelled as `"%.4g"`), or at `xat`
#' (labelled `xlab`, by default `format(xat)`), or at the multiples of a
#' numeric `xunit`, or `xlen` evenly over the box. The colours come from the
#' persistent material ([material3d()]: black after [open3d()]) and `...`:
#' the first for the box, the second (recycled) for the ticks and labels.
#'
#' As rgl 1.0.1 draws it, the box is the data's bounding box; the faces
#' whose outside points away from the viewer are drawn in the material's
#' face styles (`front`, `back`: [axes3d()] draws them as lines), all six
#' with `draw_front = TRUE`. For each axis the ticks stand on one edge of
#' the box: of the edges that run along the drawn faces' contour in rgl's
#' orientation, the one nearest the viewer on the box widened by `expand`
#' about its centre. They point along one other axis (the x axis's along z,
#' the z axis's along x, the y axis's along x or z), each tick as long as
#' the box's extent along that axis divided by `marklen` (`marklen.rel =
#' TRUE`) or `marklen` long, with its label twice as far out, adjusted
#' sideways by where the tick points on the screen. The edges are chosen
#' again whenever the view turns; [rgl.scene()]`$bbox` reports them
#' (`edges`, corner numbers as [rgl.bbox()]'s), the tick directions
#' (`tickdir`: +-1, +-2, +-3 for x, y, z), the tick lengths (`marklen`),
#' `expand` and `draw_front`.
#'
#' Tick labels use [par3d()]'s `family`, `font` and `cex`.
#'
#' @param xat,yat,zat Tick values, or `NULL`.
#' @param xunit,yunit,zunit `"pretty"`, or a tick spacing (0: by `len`).
#' @param expand How much wider than the data the box is when its edges are
#'   chosen (a number > 0).
#' @param draw_front Whether the faces towards the viewer are drawn too.
#' @param xlab,ylab,zlab Labels of `xat`, `yat`, `zat` (recycled).
#' @param xlen,ylen,zlen Number of ticks (a suggestion with `"pretty"`).
#' @param marklen,marklen.rel Tick length, see Details.
#' @param ... Material arguments (see [material3d()]).
#' @return The id of the decoration, invisibly.
#' @seealso [axes3d()], [rgl.bbox()], [decorate3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' points3d(c(-1, 2, 0.5), c(0, -2, 2.5), c(-2, 1, 2), size = 5)
#' bbox3d(color = c("#333377", "black"), emission = "#333377",
#'        specular = "#3333FF", shininess = 5, alpha = 0.8)
#' rgl.scene()$bbox$tickdir
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
bbox3d <- function(xat = NULL, yat = NULL, zat = NULL, xunit = "pretty", yunit = "pretty",
                   zunit = "pretty", expand = 1.03, draw_front = FALSE, xlab = NULL, ylab = NULL,
                   zlab = NULL, xlen = 5, ylen = 5, zlen = 5, marklen = 15.0, marklen.rel = TRUE,
                   ...) {
  axes <- list(bbox3d_axis(xat, xlab, xunit, xlen, "x"), bbox3d_axis(yat, ylab, yunit, ylen, "y"),
               bbox3d_axis(zat, zlab, zunit, zlen, "z"))
  expand <- check_number(expand, "expand")
  if (expand <= 0) stop_arg("expand", "must be greater than 0")
  draw_front <- check_flag(draw_front, "draw_front")
  marklen <- check_number(marklen, "marklen")
  if (marklen <= 0) stop_arg("marklen", "must be greater than 0")
  marklen.rel <- check_flag(marklen.rel, "marklen.rel")
  material <- material3d_call(..., width = "lwd")
  family <- par3d("family")
  size <- max(4L, min(512L, as.integer(round(16 * par3d("cex")[1]))))
  invisible(vtk_call(rglvtk_bbox_set, axes[[1]], axes[[2]], axes[[3]], marklen, marklen.rel,
                     material$color, material$alpha, material,
                     font_file_for(family[1], par3d("font")[1]), size, TRUE, expand, draw_front))
}

# One axis of bbox3d(): rgl's "pretty" unit, or rgl.bbox()'s at / unit / len,
# with labels of `at` recycled (by default format(at), as rgl labels them).
bbox3d_axis <- function(at, lab, unit, len, axis) {
  name <- function(what) paste0(axis, what)
  pretty <- is.character(unit) && length(unit) == 1L && identical(unit, "pretty")
  if (is.character(unit) && !pretty) stop_arg(name("unit"), 'must be "pretty" or a number >= 0')
  if (!is.null(at)) {
    if (!is.numeric(at)) stop_arg(name("at"), "must be numeric tick values or NULL")
    if (length(at) && !is.null(lab)) {
      if (!is.atomic(lab) || !length(lab)) stop_arg(name("lab"), "must be labels")
      lab <- rep_len(check_labels(lab, name("lab")), length(at))
    } else if (length(at)) {
      lab <- format(at)
    }
  } else if (!is.null(lab)) {
    lab <- NULL  # rgl ignores labels without tick values
  }
  out <- if (!is.null(at) && !length(at)) {
    # No ticks at all (rgl's dummy decoration for margin text).
    list(at = numeric(), lab = character(), unit = 0, len = 0L)
  } else {
    bbox_axis(at, lab, if (pretty) 0 else unit, len, axis)
  }
  out$pretty <- pretty && is.null(at)
  out
}
