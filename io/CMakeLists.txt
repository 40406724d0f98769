# overtake_io: the one copy of what writes result files: atomic file writes, CSV cells and
# files, lossless number text. Floor 1: includes nothing of the project.
overtake_add_library(overtake_io overtake::io
  SOURCES atomic_file.cc csv.cc number_text.cc output_folder.cc)
