image: images/room.pgm
origin: [0.0, 0.0, 0.0]
