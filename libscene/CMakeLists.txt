# libscene
