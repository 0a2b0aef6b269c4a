# Logic/IO: PLUS sequence files and PLUS configuration XML.
add_subdirectory(Sequence)
add_subdirectory(Config)
