<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS (0.10) configuration of the interop test: everything on 127.0.0.1.
     Unicast discovery to the peer 127.0.0.1 on the ports of participant indices
     0..MaxAutoParticipantIndex (the same well-known port mapping as Fast DDS, whose
     loopback profile probes participant ids 0..31), multicast off. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
