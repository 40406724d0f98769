# The io floor: atomic writes, CSV text and files, number text, output folders (no SUMO, milliseconds).
overtake_add_test(io_test
  SOURCES atomic_file_test.cc csv_test.cc number_text_test.cc output_folder_test.cc
  LIBS overtake::io
  LABELS unit TIMEOUT 60)
