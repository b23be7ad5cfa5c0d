<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo container profile: UDPv4 only, for DDS traffic BETWEEN containers (and with ROS 2
  nodes in other containers or on the host). Installed as
  /etc/lanegeo/fastdds/container-udp.xml; docker/compose.yaml selects it with
  LANEGEO_DDS_PROFILE. Not for tests on a developer machine: it uses every interface.

  - UDPv4 on every interface of the container's network namespace. On a compose bridge
    network that is the container's veth (plus its own loopback); with network_mode: host
    it is every host interface, so prefer the loopback profile there when all peers are
    on this host.
  - The builtin transports are off, which removes shared memory. Fast DDS uses shared
    memory only between participants it believes are on the same host (same host id,
    e.g. network_mode: host), and then both need the same /dev/shm (ipc: host or a shared
    ipc namespace) and the same uid to open each other's segment files. Containers usually
    have neither, and a container's default /dev/shm is 64 MiB, too small for several
    participants' segments plus large lane-marking samples; if shared memory is announced
    but cannot be opened, data silently does not arrive. UDP avoids all of it at the cost
    of a few copies.
  - Discovery: the default SIMPLE discovery with multicast (239.255.0.1), which works
    between containers on one user-defined bridge network and between host-network
    containers. Across hosts, or when multicast is filtered, use a discovery server
    (README "Deploy": fastdds discovery + ROS_DISCOVERY_SERVER).
  - The domain id is not in the profile: lanegeo-service takes it from ROS_DOMAIN_ID
    (docker/entrypoint.sh), as ROS 2 nodes do.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_container</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lanegeo_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lanegeo_udp_container</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
