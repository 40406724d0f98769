overtake_add_library(overtake_config overtake::config
  SOURCES config.cc
  PRIVATE_DEPS overtake::io PkgConfig::TOMLPP)
