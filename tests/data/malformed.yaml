name: [unclosed
gravity: moon
