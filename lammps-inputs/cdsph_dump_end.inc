# After the last run of a deck that included cdsph_dump.inc: closes <out>.dump (and the pictures)
# and, when the run did not end on a dump step, appends the final state as its last frame (and
# writes its picture).
if "${t_dump} > 0" then "undump cdsph"
if "${t_dump} > 0 && $(step%v_cdsph_every) != 0" then &
  "write_dump all custom ${out}.dump ${cdsph_cols} modify sort id append yes ${cdsph_mods}"
if "${t_dump} > 0 && ${image} == 1" then "undump cdsph_image"
if "${t_dump} > 0 && ${image} == 1 && $(step%v_cdsph_every) != 0" then &
  "write_dump all image ${out}.$(step:%09.0f).png ${cdsph_image} center s ${cdsph_icx} ${cdsph_icy} 0.5 zoom ${cdsph_izoom} modify ${cdsph_imods}"
