# gotiga_report: what the commands print, apart from what they compute:
# strategies (text, JSON, Graphviz), played runs and timed words, simulation
# summaries, controller re-verification, model-checking traces. It reads the
# structured results of the solver and the synthesis library and returns text.
gotiga_module(report DEPENDS gotiga::models gotiga::importers gotiga::exporters gotiga::solver gotiga::synthesis
                              gotiga::mtl2ta)
