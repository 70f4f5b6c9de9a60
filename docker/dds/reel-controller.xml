<?xml version="1.0" encoding="UTF-8" ?>
<!-- TECS Cyclone DDS configuration for one host of a multi-host run (tecs config, tecs launch --hosts;
     docs/dds.md, Network): this interface only, multicast off, unicast discovery to the peers, a 5 s
     participant lease (a link cut for less keeps every peer and what it has not yet acknowledged). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="10.79.0.12" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="10.79.0.11" />
        <Peer address="10.79.0.12" />
        <Peer address="10.79.0.13" />
      </Peers>
      <LeaseDuration>5s</LeaseDuration>
    </Discovery>
    <Internal>
      <!-- Fast recovery of a lost datagram (a lab's link loses some): heartbeats every 1 ms while
           data is unacknowledged, NACKs and ACKs at once. Cyclone's defaults (100 ms heartbeat, 100 ms
           NACK delay) stalled a lockstep loop about 90 ms per lost datagram; this costs about 5 us a
           tick when nothing is lost (docs/dds.md, Network). -->
      <HeartbeatInterval min="1ms" minsched="1ms" max="10ms">1ms</HeartbeatInterval>
      <NackDelay>0ms</NackDelay>
      <AutoReschedNackDelay>20ms</AutoReschedNackDelay>
      <PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>
      <AckDelay>1ms</AckDelay>
      <Watermarks>
        <WhcHigh>8MB</WhcHigh>
        <WhcHighInit>8MB</WhcHighInit>
        <WhcAdaptive>false</WhcAdaptive>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
