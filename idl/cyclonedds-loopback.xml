<?xml version="1.0" encoding="UTF-8" ?>
<!-- TECS default Cyclone DDS configuration: loopback only. Every TECS process uses this unless
     given another file with dash-dash-dds-config. Multicast off, unicast discovery to 127.0.0.1,
     participant indices assigned automatically (up to 120 processes per domain), short leases
     so that a dead peer is noticed within 2 s. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
    <!-- A reliable writer throttles (waits for acknowledgements) once its unacknowledged data
         passes WhcHigh. The nodes write on Cyclone's receive thread, which is the thread that
         would process those acknowledgements; so WhcHigh is set above the most a writer can
         hold (1000 samples per instance, docs/dds.md) and it never throttles: a reader that
         falls behind (a stalled recorder) loses samples, counted, and the loop goes on. -->
    <Internal>
      <Watermarks>
        <WhcHigh>8MB</WhcHigh>
        <WhcHighInit>8MB</WhcHighInit>
        <WhcAdaptive>false</WhcAdaptive>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
