<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo loopback profile: every byte of DDS traffic stays on 127.0.0.1.
  The default for the service, the clients, the tests and the demo (safe by default).

  - One UDPv4 transport restricted to 127.0.0.1; the builtin transports (UDPv4 on every
    interface, shared memory) are off, so nothing leaves loopback and no /dev/shm files
    are created.
  - Discovery is unicast only: an explicit metatraffic unicast locator (port 0 = the
    well-known port of the participant's id) replaces the default multicast locators,
    and 127.0.0.1 is the initial peer. maxInitialPeersRange = 32 lets up to 32
    participants of one domain on this host find each other (default is 4).

  Use it from ROS 2 nodes too: FASTRTPS_DEFAULT_PROFILES_FILE=<this file>
  (the participant profile is the default one).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lanegeo_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lanegeo_udp_loopback</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
