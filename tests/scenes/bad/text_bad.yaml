glint: 1
shapes:
  - {type: text, font: timrom.ttf, string: "", thickness: 0.2}
  - {type: text, font: timrom.ttf, string: "a", thickness: 0}
  - {type: text, font: timrom.ttf, string: "a", thickness: .nan}
  - {type: text, font: timrom.ttf, string: "a"}
  - {type: text, font: timrom.ttf, string: " ", thickness: 1}
