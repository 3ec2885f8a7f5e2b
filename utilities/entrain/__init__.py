"""entrain: the Python side of the project, the study tools behind the command-line scripts of
utilities/ (thresholdSearch, runStudy, tradeStudy, ...), which only put utilities/ on sys.path
and call entrain.<module>.main(). docs/utilities.md lists the modules and how to test them."""
