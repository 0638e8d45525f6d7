% What the wheelchair did and saw in the seed's story, up to the closed door d3.
exec(doopen(d1,bedroom),0,0).  exec(monopen(d1,bedroom),1,0).  sensed(neg(open(d1)),1).
sensed(neg(open(d1)),2).
exec(doopen(d2,bedroom),2,1).  exec(monopen(d2,bedroom),3,1).  sensed(open(d2),3).
exec(drive(d2,bedroom,office),4,1).  exec(move(office,study),5,1).
exec(doopen(d3,study),6,1).  exec(monopen(d3,study),7,1).  sensed(open(d3),7).
sensed(neg(open(d3)),8).
