# Logic/IO: PLUS configuration XML and PLUS sequence files.
