<?xml version="1.0"?>
<!--
  FlightGear live output of pyjsb-highalpha.

  JSBSim's own FLIGHTGEAR output type sends one FGNetFDM packet (protocol
  version 24, 408 bytes, network byte order) per output frame over UDP to
  name:port, at "rate" packets per second of simulation time.

  This file is a complete, valid JSBSim output directive; the values below
  (host 127.0.0.1, port 5550, 30 Hz) are the defaults.  The package fills in
  host, port and rate with pyjsb_highalpha.io.flightgear.live_output_directive()
  and loads the result with FGFDMExec.set_output_directive(); stock JSBSim
  takes this file as it is through the logdirectivefile option of the jsbsim
  command (see docs/flightgear.md).

  The time element makes JSBSim put the simulation time, in milliseconds, in
  the packet's cur_time field instead of the dummy value 1234567890.
  FlightGear's native-fdm receiver does not use that field (the time-of-day
  override is disabled in its FGNetFDM2Props); the replay sends the same, and
  the tests use it to match every packet with its recorded frame.

  Receiving side: FlightGear started with the options
  fdm=null and native-fdm=socket,in,30,,5550,udp (see docs/flightgear.md).
-->
<output name="127.0.0.1" type="FLIGHTGEAR" protocol="UDP" port="5550" rate="30">
  <time type="simulation" resolution="0.001"/>
</output>
