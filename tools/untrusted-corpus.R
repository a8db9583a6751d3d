# Writes the seed corpus of issue 31 into tests/testthat/ref/untrusted/: one
# small file per way an untrusted mesh file broke a reader (each crashed R,
# read heap memory, disagreed with itself or failed with an unclear error),
# and a few valid files the fuzzer (tools/fuzz-readers.R) starts from.
#   Rscript tools/untrusted-corpus.R        # from the checkout's top
# tests/testthat/test-untrusted-files.R says what each file must give.

out <- file.path("tests", "testthat", "ref", "untrusted")
dir.create(out, recursive = TRUE, showWarnings = FALSE)

# A unit square as two triangles, its texture coordinates its x and y.
square <- rbind(c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0))
square_faces <- list(c(0, 1, 2), c(0, 2, 3))

ply_sizes <- c(char = 1, uchar = 1, short = 2, ushort = 2, int = 4, uint = 4, float = 4, double = 8)

# An element: its name, its properties (c(type, name) or
# c("list", count type, value type, name)) and its rows (one vector each:
# the values in the properties' order, a list as its length then its values).
element <- function(name, props, rows) list(name = name, props = props, rows = rows)

vertex_element <- function(uv = FALSE) {
  props <- list(c("float", "x"), c("float", "y"), c("float", "z"))
  if (uv) props <- c(props, list(c("float", "u"), c("float", "v")))
  rows <- lapply(seq_len(nrow(square)), function(i) c(square[i, ], if (uv) square[i, 1:2]))
  element("vertex", props, rows)
}

face_element <- function() {
  element("face", list(c("list", "uchar", "int", "vertex_indices")),
          lapply(square_faces, function(k) c(length(k), k)))
}

# Another element, with a scalar and a list, that a reader must skip.
other_element <- function() {
  element("material", list(c("uchar", "flag"), c("list", "uchar", "float", "weights")),
          list(c(1, 3, 0.5, 0.25, 0.125), c(0, 0)))
}

ply_header <- function(format, elements, extra = character()) {
  lines <- c("ply", paste("format", format, "1.0"), extra)
  for (e in elements) {
    lines <- c(lines, sprintf("element %s %d", e$name, length(e$rows)),
               vapply(e$props, function(p) paste(c("property", p), collapse = " "), ""))
  }
  c(lines, "end_header")
}

write_ply <- function(name, format, elements, header = ply_header(format, elements)) {
  path <- file.path(out, name)
  con <- file(path, "wb")
  on.exit(close(con))
  writeBin(charToRaw(paste0(paste(header, collapse = "\n"), "\n")), con)
  endian <- if (format == "binary_big_endian") "big" else "little"
  for (e in elements) {
    for (row in e$rows) {
      if (format == "ascii") {
        writeBin(charToRaw(paste0(paste(as.character(row), collapse = " "), "\n")), con)
        next
      }
      k <- 1
      for (p in e$props) {
        write_one <- function(type, value) {
          size <- ply_sizes[[type]]
          if (type %in% c("float", "double")) writeBin(value, con, size = size, endian = endian)
          else if (size == 1) writeBin(as.raw(value %% 256), con)
          else writeBin(as.integer(value), con, size = size, endian = endian)
        }
        if (p[1] == "list") {
          n <- row[k]
          write_one(p[2], n)
          for (j in seq_len(n)) write_one(p[3], row[k + j])
          k <- k + 1 + n
        } else {
          write_one(p[1], row[k])
          k <- k + 1
        }
      }
    }
  }
  invisible(path)
}

bin <- "binary_little_endian"
# Valid files in every order and format: the fuzzer's seeds, and files
# the readers must read as the square.
write_ply("valid-ascii.ply", "ascii", list(vertex_element(TRUE), face_element()))
write_ply("valid-binary-le.ply", bin, list(vertex_element(TRUE), face_element()))
write_ply("valid-binary-be.ply", "binary_big_endian", list(vertex_element(TRUE), face_element()))
write_ply("face-before-vertex.ply", "ascii", list(face_element(), vertex_element()))
write_ply("face-before-vertex-binary.ply", bin, list(face_element(), vertex_element()))
write_ply("element-before-face-ascii.ply", "ascii", list(vertex_element(), other_element(), face_element()))
write_ply("element-before-face-binary.ply", bin, list(vertex_element(), other_element(), face_element()))
write_ply("element-before-face-texcoords.ply", "ascii",
          list(vertex_element(TRUE), other_element(), face_element()))
write_ply("element-before-face-texcoords-binary.ply", bin,
          list(vertex_element(TRUE), other_element(), face_element()))
# An element of no properties: its rows take no bytes, whatever the count.
empty <- element("nothing", list(), rep(list(numeric()), 5))
write_ply("element-no-properties.ply", "ascii", list(vertex_element(), empty, face_element()))
write_ply("element-no-properties-binary.ply", bin, list(vertex_element(), empty, face_element()))
els <- list(vertex_element(), face_element())
huge <- sub("element nothing 5", "element nothing 2147483647",
            ply_header(bin, list(vertex_element(), empty, face_element())), fixed = TRUE)
write_ply("element-no-properties-huge-count.ply", bin, els, header = huge)
# Blank and long header lines are nothing and a comment.
blank <- append(ply_header("ascii", els), "", after = 2)
write_ply("blank-header-line-ascii.ply", "ascii", els, header = blank)
write_ply("blank-header-line-binary.ply", bin, els, header = append(ply_header(bin, els), "", after = 2))
long <- paste("comment", strrep("x", 5000))
write_ply("long-header-line-ascii.ply", "ascii", els, header = append(ply_header("ascii", els), long, after = 2))
write_ply("long-header-line-binary.ply", bin, els, header = append(ply_header(bin, els), long, after = 2))
# Counts not in decimal digits: errors, since readers disagree on them.
for (count in c("1e1", "0x3")) {
  h <- sub("element vertex 4", paste("element vertex", count), ply_header("ascii", els), fixed = TRUE)
  write_ply(sprintf("count-%s.ply", count), "ascii", els, header = h)
}

# "end_header" followed by a blank character and binary data with no
# '\n': the body started past the end of the file (found by the fuzzer).
h <- ply_header(bin, els)
h[length(h)] <- paste0("end_header\v", rawToChar(as.raw(c(1, 2, 3))))
writeBin(charToRaw(paste(h, collapse = "\n")), file.path(out, "end-header-no-line-end.ply"))

# Binary STL files whose 32-bit count is 2^31 (R's NA_integer_) or more:
# errors naming the file, the count larger than the bytes.
stl_binary <- function(name, count_bytes, header = raw(80)) {
  path <- file.path(out, name)
  con <- file(path, "wb")
  on.exit(close(con))
  writeBin(header, con)
  writeBin(as.raw(count_bytes), con)
  writeBin(c(0, 0, 1, t(square[c(1, 2, 3), ])), con, size = 4, endian = "little")
  writeBin(raw(2), con)
}
stl_binary("stl-count-2e31.stl", c(0, 0, 0, 0x80))
stl_binary("stl-count-2e32-1.stl", c(0xff, 0xff, 0xff, 0xff))
stl_binary("valid-binary.stl", c(1, 0, 0, 0))
# A NUL before other bytes in the header: rawToChar() refused it (found by
# tools/fuzz-readers.R).
stl_binary("stl-header-embedded-nul.stl", c(1, 0, 0, 0), header = c(as.raw(c(0, 0, 0x4b)), raw(77)))
writeLines(c("solid square", unlist(lapply(square_faces, function(k) {
  c("  facet normal 0 0 1", "    outer loop", sprintf("      vertex %g %g %g", square[k + 1, 1], square[k + 1, 2],
                                                       square[k + 1, 3]), "    endloop", "  endfacet")
})), "endsolid square"), file.path(out, "valid-ascii.stl"))
writeLines(c("# the square", sprintf("v %g %g %g", square[, 1], square[, 2], square[, 3]),
             sprintf("vt %g %g", square[, 1], square[, 2]), "vn 0 0 1",
             "f 1/1/1 2/2/1 3/3/1", "f 1/1/1 3/3/1 4/4/1"), file.path(out, "valid-obj.txt"))  # .txt: R CMD check takes .obj for object files
cat("wrote", length(dir(out)), "files in", out, "\n")
