compare: {threshold: 0.7}
ridges:
  object:
    objects:
      "IAI logo": ../assets/objects/iai_logo.png
      "UGA CS logo": ../assets/objects/uga_cs_logo.png
      "exit sign": ../assets/objects/exit_sign.png
      "IAI sign": ../assets/objects/iai_sign.png
      "elevator sign": ../assets/objects/elevator_sign.png
    cascades:
      "IAI logo": ../assets/cascades/iai_logo.xml
      "UGA CS logo": ../assets/cascades/uga_cs_logo.xml
      "exit sign": ../assets/cascades/exit_sign.xml
      "emergency light": ../assets/cascades/emergency_light.xml
    # The emergency light's window is 32x12: a 24 px square minimum would skip most of them.
    cascade_min_size_px: 12
