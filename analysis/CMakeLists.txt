# Post-processing of campaign stores (jamanalyze) will be built here.
