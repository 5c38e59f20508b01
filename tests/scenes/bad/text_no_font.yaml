glint: 1
shapes:
  - {type: text, font: no_such_font.ttf, string: "glint", thickness: 0.2}
