<?xml version="1.0" encoding="UTF-8"?>
<!-- EMTrust's built-in magneto-optic simulator (emtrust simulate, emtrust devices): the paper's
     setup (Feuerstein et al. 2008) with its true geometry and calibrations. Lengths in mm, times
     in s, angles in degrees, matrices 16 numbers row-major (AToB maps A points to B). -->
<PlusConfiguration version="2.1">
  <DataCollection StartupDelaySec="0">
    <DeviceSet Name="EMTrust simulator"
      Description="Simulated optical tracker, EM tracker with field distortion, flexible LUS transducer and oblique laparoscope"/>
    <Device Id="EMTrustSimulator" Type="EMTrustSimulator">
      <!-- Transmitter placement and the true hand-eye X (Shaft to ShaftBody), Y (EmTracker to EmBody). -->
      <Setup
        EmBodyToTracker="1 0 0 150  0 0.8 -0.6 -80  0 0.6 0.8 -1200  0 0 0 1"
        ShaftToShaftBody="0.36 0.48 -0.8 12  -0.8 0.6 0 -35  0.48 0.64 0.6 240  0 0 0 1"
        EmTrackerToEmBody="0.6 0 0.8 -40  0 1 0 25  -0.8 0 0.6 60  0 0 0 1"/>
      <WorkingVolume MinMm="200 -150 -150" MaxMm="360 150 150"/>
      <OpticalTracker RateHz="60" LatencySec="0.004" JitterSec="0.0005"
        NoisePositionMm="0.4" NoiseRotationDeg="0.12"/>
      <EmTracker RateHz="40" LatencySec="0.035" JitterSec="0.001"
        NoisePositionMm="1.4" NoiseRotationDeg="0.5" MaxFitResidual="0.1"/>
      <!-- Bending section as a constant-curvature arc from BendBase to BendEnd; the sensors on the
           10 mm tip's surface, 10 mm before and 8 mm after it. -->
      <Transducer DiameterMm="10" BendLengthMm="30" MaxBendDeg="90"
        ShaftToBendBase="1 0 0 -5.85  0 1 0 0  0 0 1 -10  0 0 0 1"
        TipToBendEnd="1 0 0 -5.85  0 1 0 0  0 0 1 8  0 0 0 1"
        TipToTipBody="0 -1 0 10  1 0 0 30  0 0 1 -15  0 0 0 1"/>
      <!-- Static distortion: the operating-table plate 100 mm under the working volume. -->
      <Plate PointMm="0 0 -250" Normal="0 0 1" Reflection="0.1"/>
      <!-- Dynamic distortion: a steel rod of 10 mm diameter (induced dipole, alpha = 3 (D/2)^3). -->
      <Rod DiameterMm="10" LengthMm="250" PolarizabilityMm3="375"/>
      <!-- 30 degree forward-oblique telescope; CameraToLapBody and TelescopeToLapBody at telescope
           angle 0; OpenCV intrinsics and distortion (k1 k2 p1 p2 k3); PAL frames at 25 fps. -->
      <Laparoscope TelescopeAxisPointMm="0 -40 0" TelescopeAxis="0 0 1"
        CameraToLapBody="1 0 0 0  0 0.8660254037844387 -0.5 -40  0 0.5 0.8660254037844387 300  0 0 0 1"
        TelescopeToLapBody="1 0 0 0  0 1 0 30  0 0 1 60  0 0 0 1"
        Width="720" Height="576" FocalLengthPx="620 620" PrincipalPointPx="360 288"
        Distortion="-0.32 0.12 0 0 0"
        RateHz="25" LatencySec="0.06" JitterSec="0.002"/>
      <!-- B-scan: ImageToTip without the pixel spacing, which PixelSpacingMm adds. -->
      <Ultrasound Width="820" Height="616" PixelSpacingMm="0.05 0.1"
        ImageToTip="0 1 0 10.85  0 0 1 0  1 0 0 -10  0 0 0 1"
        RateHz="30" LatencySec="0.08" JitterSec="0.002"/>
      <OutputChannels>
        <OutputChannel Id="EMTrustStream" />
      </OutputChannels>
    </Device>
  </DataCollection>
  <!-- Served as PlusServer serves the hardware set (emtrust devices --config this file): the
       tracking and the B-scans on one port, the laparoscope video on the next, so that the
       tracking never waits on the wire behind a video frame (emtrust run --upstream twice). -->
  <PlusOpenIGTLinkServer ListeningPort="18944" SendValidTransformsOnly="true"
                         OutputChannelId="EMTrustStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="TRANSFORM" />
        <Message Type="IMAGE" />
      </MessageTypes>
      <TransformNames>
        <Transform Name="ShaftBodyToTracker" />
        <Transform Name="EmBodyToTracker" />
        <Transform Name="LapBodyToTracker" />
        <Transform Name="TelescopeToTracker" />
        <Transform Name="TipBodyToTracker" />
        <Transform Name="ShaftToEmTracker" />
        <Transform Name="TipToEmTracker" />
      </TransformNames>
      <ImageNames>
        <Image Name="Image" EmbeddedTransformToFrame="Image" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>
  <PlusOpenIGTLinkServer ListeningPort="18945" SendValidTransformsOnly="true"
                         OutputChannelId="EMTrustStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="IMAGE" />
      </MessageTypes>
      <ImageNames>
        <Image Name="Video" EmbeddedTransformToFrame="Video" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>
</PlusConfiguration>
